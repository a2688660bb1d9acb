// Everything a result file holds, in memory: the master builds it while results
// arrive, io writes it (atomically) and reads it back for --resume.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/parameters.hpp"
#include "search/internal_motion.hpp"
#include "search/resolve.hpp"
#include "search/work.hpp"

namespace thom {

enum class CellStatus : std::int8_t {
  Proved = 0,     // the counts hold for every parameter of the cell
  Boundary = 1,   // not proved at the finest refinement: a region boundary (or a
                  // degenerate root) crosses the cell
  Undecided = 2,  // not finished (interrupted run)
  Refined = 3,    // split into finer cells, which carry the answer
};

struct CellState {
  Parameters params;        // the cell's parameter box
  std::int32_t parent = -1;  // index of the cell it was refined from
  std::int32_t depth = 0;
  CellStatus status = CellStatus::Undecided;
  bool complete = false;    // all its items are done and `report` is resolved
  CaseCollector collected;  // raw item results (kept in checkpoints until complete)
  CaseReport report;        // valid when complete
  InternalMotion internal_motion;
  std::vector<Box<2>> singular_set;  // joint boxes covering {σ = 0} ∪ bands, if asked
  double seconds = 0.0;     // summed over its items
};

struct RankBalance {
  std::uint64_t boxes = 0;  // boxes processed by the rank
  std::uint64_t items = 0;  // work items it ran
  double busy_seconds = 0.0;
  double idle_seconds = 0.0;
};

struct Balance {
  std::vector<RankBalance> ranks;  // index = MPI rank
  std::uint64_t requests = 0;      // donation requests the master sent to busy workers
  std::uint64_t donations = 0;     // donations that carried boxes
  std::uint64_t donated_boxes = 0;
};

struct RunRecord {
  std::string version;
  std::string config_path;
  std::string config_text;
  std::int32_t ranks = 1;
  std::string status = "running";  // running | complete | interrupted
  double wall_seconds = 0.0;       // over all runs of the job (resumes add up)
  bool is_sweep = false;
  std::vector<std::string> sweep_parameters;  // names of the swept parameters
  std::vector<CellState> cells;               // one for a single case
  Balance balance;
  // The checkpoint: every item handed out or queued and not completed.
  std::uint64_t next_item_id = 0;
  std::vector<WorkItem> outstanding;
};

}  // namespace thom
