// The HDF5 result file (layout: io/FORMAT.md). Written to a temporary file beside the
// target and renamed over it, so the target is always a complete, readable file.
#pragma once

#include <stdexcept>
#include <string>

#include "io/run_record.hpp"

namespace thom {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes the whole record (atomically replacing `path`). Throws FileError.
void write_run_file(const std::string& path, const RunRecord& run);

/// Reads a file written by write_run_file (for --resume). Throws FileError with one
/// line naming the file and what is wrong (not HDF5, not a thom file, damaged, ...).
RunRecord read_run_file(const std::string& path);

/// Checks that `path` can be created or replaced, without touching an existing file.
/// Throws FileError.
void check_writable(const std::string& path);

}  // namespace thom
