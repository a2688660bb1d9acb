#include "mpi/driver/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "io/boundary_witness.hpp"
#include "io/job_config.hpp"
#include "io/parameter_index.hpp"
#include "mpi/driver/collision_summary.hpp"
#include "mpi/driver/verification.hpp"

namespace thom {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string point(const Box<2>& b) { return fmt("(%.12f, %.12f)", mid(b(0)), mid(b(1))); }
std::string image(const Box<2>& b) { return fmt("rho^2 = %.10f, z = %+.10f", mid(b(0)), mid(b(1))); }

void print_case(std::ostream& out, const RunRecord& run, const CellState& c) {
  const CaseReport& r = c.report;
  const InternalMotion& im = c.internal_motion;
  if (im.lines.empty()) {
    out << "internal motion: none\n";
  } else {
    out << "internal motion: " << im.lines.size() << " line(s)";
    const bool bands = im.set_aside && !r.straddling;  // else the lines themselves are listed
    if (r.straddling)
      out << " for some robots of the box, not provably for all (it may straddle the onset of internal "
             "motion, d4 = d3 at r3 = 0):";
    else if (bands)
      out << ", bands set aside unsearched (counts not proved: det Df does not factor, or p_x is not "
             "proved to cross zero at a line, as at the double line of the onset d4 = d3, r3 = 0):";
    else
      out << " (searched through; roots on them are no cusps or nodes):";
    for (const Interval& b : bands ? im.bands : im.lines) out << fmt(" theta3 in [%.9f, %.9f]", lo(b), hi(b));
    out << "\n";
  }
  if (r.straddling)
    out << "cusps, nodes: not searched: some robots of the box may have internal motion and others not (two\n"
           "  classes), so no count can hold for all of it (split the box at the onset, or sweep it)\n";
  if (r.cusps_searched) {
    out << "cusps: " << r.cusps.size() << (r.cusps_proved() ? " (proved; nothing undecided)" : " certified, ")
        << (r.cusps_proved() ? "" : std::to_string(r.cusp_undecided.size()) + " boxes undecided") << posture_tag(c)
        << fmt("   [%.3f s, %.0f boxes]\n", r.cusp_seconds, static_cast<double>(r.cusp_stats.boxes));
    for (std::size_t i = 0; i < r.cusps.size(); ++i)
      out << "  c" << i + 1 << "  (theta2, theta3) = " << point(r.cusps[i].tight) << "   "
          << image(r.cusps[i].workspace) << cusp_access_tag(c, i) << "\n";
  }
  if (r.nodes_searched) {
    out << "nodes: " << r.nodes.size() << (r.nodes_proved() ? " (proved; nothing undecided)" : " certified, ")
        << (r.nodes_proved() ? "" : std::to_string(r.node_undecided.size() + r.pair_undecided.size()) + " boxes undecided")
        << fmt("   [%.3f s, %.0f boxes]\n", r.node_seconds, static_cast<double>(r.node_stats.boxes));
    for (std::size_t i = 0; i < r.nodes.size(); ++i)
      out << "  n" << i + 1 << "  " << point(r.nodes[i].first) << " & " << point(r.nodes[i].second) << "   "
          << image(r.nodes[i].workspace) << node_access_tag(c, i) << "\n";
  }
  if (const std::size_t moving = r.root_motion_boxes())
    out << "undecided: " << moving << " box(es) narrower than their root's motion over the parameter box (no box that\n"
           "  small holds it for every robot); continuation, which proves counts for the whole box instead,\n"
           "  needs the cusps searched ([search] cusps = yes)\n";
  const auto bifurcates = [](const auto& boxes) {
    return std::any_of(boxes.begin(), boxes.end(), [](const auto& u) { return u.why == Undecided::Bifurcation; });
  };
  if (bifurcates(r.cusp_undecided) || bifurcates(r.node_undecided) || bifurcates(r.pair_undecided))
    out << "undecided: for some robot of the box a root may be singular or on the border of J, so the count may\n"
           "  change inside it; the continuation stopped at its first such box (its box counts are not kept);\n"
           "  a sweep of the box ([sweep], refine_depth) finds where\n";
  print_collision(out, c);
  (void)run;
}

// The sweep's leaves: how many are proved, and the classes of the proved ones.
void print_sweep(std::ostream& out, const CellState* cells, std::size_t n) {
  // (cusps, nodes, internal motion) of proved leaves; -1: not searched.
  std::map<std::tuple<int, int, int>, int> classes;
  int leaves = 0, proved = 0, given_up = 0;
  std::size_t n_sweep = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const CellState& c = cells[i];
    if (c.role != CellRole::Sweep) continue;  // a verification design, not a cell of the sweep
    n_sweep += 1;
    given_up += c.report.given_up ? 1 : 0;
    if (c.status == CellStatus::Refined) continue;
    ++leaves;
    if (c.status == CellStatus::Proved) {
      ++proved;
      ++classes[{c.report.cusps_searched ? static_cast<int>(c.report.cusps.size()) : -1,
                 c.report.nodes_searched ? static_cast<int>(c.report.nodes.size()) : -1,
                 c.internal_motion.everywhere() ? 1 : 0}];
    }
  }
  out << "sweep: " << n_sweep << " cells, " << leaves << " leaves, " << proved << " proved, " << leaves - proved
      << " boundary/undecided";
  if (given_up > 0)
    out << " (" << given_up << " cells given up at their first undecided box or past their cell_budget)";
  out << "\n";
  auto count_of = [](int n, const char* what) {
    return n < 0 ? std::string(what) + " not searched" : std::to_string(n) + " " + what;
  };
  for (const auto& [k, count] : classes)
    out << "  " << count_of(std::get<0>(k), "cusps") << ", " << count_of(std::get<1>(k), "nodes")
        << (std::get<2>(k) ? ", internal motion" : "") << ": " << count << " cells\n";
}

std::string counts_text(std::int32_t cusps, std::int32_t nodes) {
  std::string t;
  if (cusps >= 0) t += std::to_string(cusps) + " cusps";
  if (nodes >= 0) t += (t.empty() ? "" : ", ") + std::to_string(nodes) + " nodes";
  return t;
}

// Designs per proved cell as the record's config asks ([sweep] verify), 0 if none.
int verify_per_cell(const RunRecord& run) {
  try {
    return parse_config(run.config_path, run.config_text).verify;
  } catch (const ConfigError&) {
    return 0;
  }
}

void print_verification(std::ostream& out, const RunRecord& run) {
  const VerifyTally t = tally_verification(run);
  if (t.checked == 0 && verify_per_cell(run) == 0) return;
  out << "verify: " << t.checked << " designs in " << t.cells << " proved cells: " << t.disagreements
      << " disagreements, " << t.inconclusive << " inconclusive\n";
  for (const VerifyRecord& v : run.verified) {
    if (v.verdict != Verdict::Disagrees) continue;
    const CellState& cell = run.cells.at(v.cell);
    std::string design, cell_box;
    for (const std::string& name : run.sweep_parameters) {
      const int p = parameter_index(name);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s = %.17g", design.empty() ? "" : ", ", name.c_str(), lo(v.design[p]));
      design += buf;
      std::snprintf(buf, sizeof buf, ", %s in [%.17g, %.17g]", name.c_str(), lo(cell.params[p]), hi(cell.params[p]));
      cell_box += buf;
    }
    const SearchCounts claimed = counts_of(cell.report);
    out << "VERIFY DISAGREEMENT: design " << design << " (sample " << v.sample << " of cell " << v.cell << cell_box
        << "): the cell is proved with " << counts_text(claimed.cusps, claimed.nodes) << ", the design with "
        << counts_text(v.cusps, v.nodes) << "\n";
  }
}

void print_boundaries(std::ostream& out, const RunRecord& run) {
  const std::vector<BoundaryRecord> records = certify_boundaries(run);
  if (records.empty()) return;
  const BoundaryTally t = tally_boundaries(records);
  out << "boundaries: " << t.leaves << " leaves with witnesses: " << t.certified
      << " certified (two designs inside proved with different counts";
  if (t.onset > 0) out << ", or, " << t.onset << " of them, the onset of internal motion inside";
  out << "), " << t.unexplained << " unexplained";
  if (t.pending > 0) out << ", " << t.pending << " not finished";
  out << "\n";
}

// [sweep] retry_precision: leaves left unexplained by their witnesses, searched again.
void print_retries(std::ostream& out, const RunRecord& run) {
  int retried = 0, proved = 0, open = 0;
  for (const CellState& c : run.cells) {
    if (c.role != CellRole::Sweep || !c.retried) continue;
    ++retried;
    proved += c.complete && c.status == CellStatus::Proved ? 1 : 0;
    open += c.complete ? 0 : 1;
  }
  if (retried == 0) return;
  out << "searched again: " << retried << " leaves their witnesses left unexplained, " << proved
      << " proved by the second search (their witnesses verify them)";
  if (open > 0) out << ", " << open << " not finished";
  out << "\n";
}

}  // namespace

int exit_status(const RunRecord& run) { return tally_verification(run).disagreements > 0 ? 3 : 0; }

void print_summary(std::ostream& out, const RunRecord& run, const std::string& output_path) {
  out << "thom " << run.version << ": " << run.config_path << " (" << run.ranks << " rank"
      << (run.ranks > 1 ? "s, " + std::to_string(run.ranks - 1) + " worker" + (run.ranks > 2 ? "s" : "") : "")
      << ")\n";
  if (run.is_sweep) {
    print_sweep(out, run.cells.data(), run.cells.size());
    print_verification(out, run);
    print_boundaries(out, run);
    print_retries(out, run);
  } else if (!run.cells.empty() && run.cells[0].complete)
    print_case(out, run, run.cells[0]);
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.2f", run.wall_seconds);
  out << "written " << output_path << " (status " << run.status << ", " << wall << " s wall)\n";
}

}  // namespace thom
