// Writes the sample result files that check_layout.py inspects with h5py:
//   io_write_sample SWEEP_FILE SINGLE_FILE
#include <cstdio>

#include "io/result_file.hpp"
#include "sample_run.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SWEEP_FILE SINGLE_FILE\n", argv[0]);
    return 2;
  }
  try {
    thom::write_run_file(argv[1], thom::samples::interrupted_sweep_record());
    thom::write_run_file(argv[2], thom::samples::case_e_record(true));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
