#include "sample_run.hpp"

#include "io/job_config.hpp"
#include "search/case_analysis.hpp"

namespace thom::samples {
namespace {

const char* kCaseE =
    "[manipulator]\n"
    "d2 = 1\n"
    "d3 = 1.5\n"
    "d4 = 0.7\n"
    "r2 = 0.5\n";

const char* kCaseF =
    "[manipulator]\n"
    "d2 = 1\n"
    "d3 = 0.5\n"
    "d4 = 1.3\n"
    "r2 = 0.2\n";

JobConfig config(const std::string& text) { return parse_config("sample.cfg", text); }

// Runs the items of one cell whose index `done(i)` accepts into `cell`, and returns the
// others (the work still outstanding).
template <class Done>
std::vector<WorkItem> run_items(const CaseAnalysis& an, std::vector<WorkItem> items, CellState& cell, Done done) {
  std::vector<WorkItem> left;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (done(i)) cell.collected.add(an.run(items[i]));
    else left.push_back(std::move(items[i]));
  }
  return left;
}
bool all(std::size_t) { return true; }

// What the driver does when a cell's last item is in: resolve, keep only the report.
void finish(const CaseAnalysis& an, CellState& cell, CellStatus status) {
  cell.report = cell.collected.resolve(an);
  cell.seconds = cell.report.cusp_seconds + cell.report.node_seconds;
  cell.collected = CaseCollector();
  cell.complete = true;
  cell.status = status;
}

RunRecord base_record(const std::string& text) {
  RunRecord r;
  r.version = "0.1.0-test";
  r.config_path = "jobs/sample.cfg";
  r.config_text = text;
  r.ranks = 3;
  r.wall_seconds = 12.5;
  r.balance.ranks = {{0, 0, 0.0, 12.5}, {1234, 7, 11.25, 1.25}, {987, 5, 10.5, 2.0}};
  r.balance.requests = 4;
  r.balance.donations = 3;
  r.balance.donated_boxes = 17;
  return r;
}

}  // namespace

RunRecord case_e_record(bool search_nodes) {
  const std::string text = std::string(kCaseE) + "[search]\nnodes = " + (search_nodes ? "yes" : "no") + "\n";
  const JobConfig c = config(text);
  RunRecord r = base_record(text);
  r.status = "complete";
  CellState cell;
  cell.params = c.manipulator;
  const CaseAnalysis an(c.manipulator, c.search);
  cell.internal_motion = an.internal_motion();
  std::uint64_t id = 0;
  run_items(an, an.initial_items(0, id), cell, all);
  finish(an, cell, CellStatus::Proved);
  r.cells.push_back(std::move(cell));
  r.next_item_id = id;
  return r;
}

RunRecord interrupted_sweep_record() {
  const std::string text = std::string(kCaseF) + "[search]\ncusp_precision = 0.05\n[sweep]\nd3 = [0.5, 1.5] / 2\nrefine_depth = 1\n";
  RunRecord r = base_record(text);
  r.is_sweep = true;
  r.sweep_parameters = {"d3"};
  std::uint64_t id = 0;

  {  // cell 0: case f, complete
    const JobConfig c = config(kCaseF);
    CellState cell;
    cell.params = c.manipulator;
    const CaseAnalysis an(c.manipulator, c.search);
    cell.internal_motion = an.internal_motion();
    run_items(an, an.initial_items(0, id), cell, all);
    finish(an, cell, CellStatus::Proved);
    // Node points lie on the singular set: boxes around them stand in for a covering.
    for (const NodeRecord& n : cell.report.nodes) {
      cell.singular_set.push_back(n.first);
      cell.singular_set.push_back(n.second);
    }
    r.cells.push_back(std::move(cell));
  }
  {  // cell 1: case e, coarse, interrupted when its cusp items were done and, of its node
     // items, those holding certified ball roots or undecided boxes at this precision
    JobConfig c = config(kCaseE);
    c.search.cusp_precision = 0.05;
    c.search.node_precision = 0.1;
    c.search.floor = 0.1;  // no attack below the precisions: undecided boxes stay
    CellState cell;
    cell.params = c.manipulator;
    const CaseAnalysis an(c.manipulator, c.search);
    cell.internal_motion = an.internal_motion();
    for (WorkItem& item : an.initial_items(1, id)) {
      ItemResult res = an.run(item);
      const bool telling = item.kind == SearchKind::Cusp || !res.ball_roots.empty() ||
                           !res.node_undecided.empty() || !res.pair_undecided.empty();
      if (telling) cell.collected.add(res);
      else r.outstanding.push_back(std::move(item));
    }
    cell.seconds = cell.collected.cusp_seconds + cell.collected.node_seconds;
    r.cells.push_back(std::move(cell));
  }
  {  // cell 2: refined from cell 1, cusps only, at a precision too coarse to decide all
    JobConfig c = config(kCaseE);
    c.manipulator.d3 = Interval(1.5, 1.5000001, true);
    c.search.cusp_precision = 0.05;
    c.search.search_nodes = false;
    CellState cell;
    cell.params = c.manipulator;
    cell.parent = 1;
    cell.depth = 1;
    const CaseAnalysis an(c.manipulator, c.search);
    cell.internal_motion = an.internal_motion();
    run_items(an, an.initial_items(2, id), cell, all);
    finish(an, cell, CellStatus::Boundary);
    r.cells.push_back(std::move(cell));
  }
  {  // cell 3: verification design 1 of cell 0, its cusp items done, its node items outstanding
    JobConfig c = config(kCaseF);
    c.search.cusp_precision = 1e-4;
    CellState cell;
    cell.params = c.manipulator;
    cell.role = CellRole::Verification;
    cell.verifies = 0;
    cell.sample = 1;
    const CaseAnalysis an(c.manipulator, c.search);  // (its internal motion is not kept)
    for (WorkItem& item : an.initial_items(3, id)) {
      if (item.kind == SearchKind::Cusp) cell.collected.add(an.run(item));
      else r.outstanding.push_back(std::move(item));
    }
    cell.seconds = cell.collected.cusp_seconds;
    r.cells.push_back(std::move(cell));
  }
  // Finished designs of cell 0: one agrees, one inconclusive.
  const CellState& f = r.cells[0];
  VerifyRecord agrees;
  agrees.design = f.params;
  agrees.cell = 0;
  agrees.sample = 0;
  agrees.cusps = static_cast<std::int32_t>(f.report.cusps.size());
  agrees.nodes = static_cast<std::int32_t>(f.report.nodes.size());
  agrees.verdict = Verdict::Agrees;
  agrees.seconds = 0.125;
  VerifyRecord unsure = agrees;
  unsure.sample = 2;
  unsure.design.d3 = Interval(0.5000000000000001, 0.5000000000000001, true);
  unsure.nodes = 1;
  unsure.verdict = Verdict::Inconclusive;
  r.verified = {agrees, unsure};
  r.next_item_id = id;
  return r;
}

}  // namespace thom::samples
