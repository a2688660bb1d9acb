// Everything a result file holds, in memory: the master builds it while results
// arrive, io writes it (atomically) and reads it back for --resume.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "collision/collision_report.hpp"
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

/// What a cell is for. Verification cells ([sweep] verify = N) are point designs drawn
/// inside a proved sweep cell and solved as single robots; they are no sweep cells.
enum class CellRole : std::int8_t {
  Sweep = 0,         // the single case, or a cell of the sweep grid or its refinement
  Verification = 1,  // a design checking the counts of the proved cell `verifies`
  Witness = 2,       // a design solved inside the boundary leaf `verifies` ([sweep] witnesses)
};

/// A verification design against its cell (/verify/verdict).
enum class Verdict : std::int8_t {
  Agrees = 0,        // fully proved, same counts as the cell
  Disagrees = 1,     // fully proved, other counts: the cell's proof is wrong somewhere
  Inconclusive = 2,  // the design's own search left something undecided
};

struct CellState {
  Parameters params;        // the cell's parameter box
  std::int32_t parent = -1;  // index of the cell it was refined from
  std::int32_t depth = 0;
  CellStatus status = CellStatus::Undecided;
  bool complete = false;    // all its items are done and `report` is resolved
  bool retried = false;     // a leaf its witnesses left unexplained, searched again (or being)
  CaseCollector collected;  // raw item results (kept in checkpoints until complete)
  CaseReport report;        // valid when complete
  InternalMotion internal_motion;
  std::vector<Box<2>> singular_set;  // joint boxes covering {det Df = 0} (lines included), if asked
  double seconds = 0.0;     // summed over its items
  CellRole role = CellRole::Sweep;
  std::int32_t verifies = -1;  // Verification: index of the proved cell it checks
  std::int32_t sample = -1;    // Verification: index of the design among that cell's
  CollisionCollector collision_collected;  // raw boxes of the collision paving (until complete)
  CollisionReport collision;               // the collision analysis, when asked for (complete)
};

/// A finished verification design (/verify) or boundary witness (/witness).
struct VerifyRecord {
  CellRole role = CellRole::Verification;  // Verification or Witness
  Parameters design;          // the swept parameters single doubles, the others as in the cell
  std::int32_t cell = -1;     // index of the proved sweep cell (witness: of the boundary leaf)
  std::int32_t sample = 0;    // index of the design among the cell's
  std::int32_t cusps = -1;    // the design's counts; -1: that search did not run
  std::int32_t nodes = -1;
  Verdict verdict = Verdict::Inconclusive;  // witness: Agrees when fully proved
  std::int8_t internal_motion = 0;  // the design's: 0 none, 1 lines (as /sweep/internal_motion)
  double seconds = 0.0;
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
  std::vector<CellState> cells;  // one for a single case; verification cells not finished
                                 // come last, after every sweep cell
  std::vector<VerifyRecord> verified;  // finished verification designs and boundary witnesses
  Balance balance;
  // The checkpoint: every item handed out or queued and not completed.
  std::uint64_t next_item_id = 0;
  std::vector<WorkItem> outstanding;
  // Grid cells [grid_next, grid_end) of the sweep (or of its slice) are not made yet: a
  // sweep's cells are made from their grid index as the queue needs them.
  std::uint64_t grid_next = 0, grid_end = 0;
};

/// The verification designs of a record, counted (root attributes, summary, exit status).
struct VerifyTally {
  std::size_t checked = 0, cells = 0, disagreements = 0, inconclusive = 0;
};
inline VerifyTally tally_verification(const RunRecord& run) {
  VerifyTally t;
  std::set<std::int32_t> cells;
  for (const VerifyRecord& v : run.verified) {
    if (v.role != CellRole::Verification) continue;
    ++t.checked;
    cells.insert(v.cell);
    if (v.verdict == Verdict::Disagrees) ++t.disagreements;
    if (v.verdict == Verdict::Inconclusive) ++t.inconclusive;
  }
  t.cells = cells.size();
  return t;
}

}  // namespace thom
