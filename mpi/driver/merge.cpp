#include "mpi/driver/merge.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "io/job_config.hpp"
#include "io/result_file.hpp"
#include "io/stored_config.hpp"
#include "mpi/driver/cell_order.hpp"
#include "mpi/driver/summary.hpp"

namespace thom {

int merge_slices(const std::string& output, const std::vector<std::string>& inputs) {
  RunRecord merged;
  JobConfig config;
  try {
    check_output(output, inputs);  // never over one of the slices
    for (std::size_t f = 0; f < inputs.size(); ++f) {
      RunRecord r = read_run_file(inputs[f]);
      if (!r.is_sweep) throw FileError(inputs[f] + ": not a sweep file");
      if (r.status != "complete") throw FileError(inputs[f] + ": slice not complete (status " + r.status + ")");
      if (f == 0) {
        merged = r;
        merged.cells.clear();
        merged.verified.clear();
        merged.balance = Balance();
        merged.wall_seconds = 0.0;
        config = stored_config(r, inputs[f]);
      } else if (r.config_text != merged.config_text) {
        throw FileError(inputs[f] + ": a slice of another sweep than " + inputs[0]);
      } else {
        stored_config(r, inputs[f]);  // its cells belong to the sweep
      }
      const std::int32_t offset = static_cast<std::int32_t>(merged.cells.size());
      for (CellState& c : r.cells) {
        if (c.parent >= 0) c.parent += offset;
        if (c.verifies >= 0) c.verifies += offset;
        merged.cells.push_back(std::move(c));
      }
      for (VerifyRecord& v : r.verified) {
        v.cell += offset;
        merged.verified.push_back(v);
      }
      merged.ranks = std::max(merged.ranks, r.ranks);
      merged.wall_seconds = std::max(merged.wall_seconds, r.wall_seconds);
      merged.next_item_id = std::max(merged.next_item_id, r.next_item_id);
      Balance& b = merged.balance;
      if (b.ranks.size() < r.balance.ranks.size()) b.ranks.resize(r.balance.ranks.size());
      for (std::size_t i = 0; i < r.balance.ranks.size(); ++i) {
        b.ranks[i].boxes += r.balance.ranks[i].boxes;
        b.ranks[i].items += r.balance.ranks[i].items;
        b.ranks[i].busy_seconds += r.balance.ranks[i].busy_seconds;
        b.ranks[i].idle_seconds += r.balance.ranks[i].idle_seconds;
      }
      b.requests += r.balance.requests;
      b.donations += r.balance.donations;
      b.donated_boxes += r.balance.donated_boxes;
    }
    // Neighbouring slices must tile the grid exactly once.
    std::vector<const Parameters*> tops;
    for (const CellState& c : merged.cells)
      if (c.parent < 0 && c.role == CellRole::Sweep) tops.push_back(&c.params);
    const std::uint64_t expected = sweep_cell_count(config.sweep);
    if (tops.size() != expected)
      throw FileError(output + ": the slices hold " + std::to_string(tops.size()) + " grid cells, the sweep has " +
                      std::to_string(expected));
    put_in_canonical_order(merged, config.sweep);
    merged.outstanding.clear();
    merged.grid_next = merged.grid_end = expected;
    merged.status = "complete";
    write_run_file(output, merged);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "thom_mpi: %s\n", e.what());
    return 2;
  } catch (const FileError& e) {
    std::fprintf(stderr, "thom_mpi: %s\n", e.what());
    return 2;
  }
  print_summary(std::cout, merged, output);
  return exit_status(merged);
}

}  // namespace thom
