// Random robots (issue 11, part 4): seeded random designs of tests/random/
// random_designs.hpp, orthogonal and general, each solved by thom (J = the whole torus,
// cusp precision 1e-4, node precision 1e-10) and checked against the oracle's census
// (tests/reference: singular curves traced in MPFR, no interval analysis):
//  - every certified box holds the root MPFR Newton finds from its midpoint (always);
//  - a search thom says is proved has the oracle's count, and every oracle root lies in
//    exactly one of its certified boxes (cusps; both points of nodes);
//  - a search not proved loses nothing: every oracle root lies in a certified box, an
//    undecided box or a box left pending when the design hit its budget.
// Each design gets a budget of boxes (deterministic, unlike a time limit): a design that
// hits it is not proved and only the nothing-lost check applies. The designs of each
// family are taken in order (seed 1, index 0, 1, ...) until kFinished of them have
// finished within the budget; every design taken is checked, none is skipped (so the
// test gets faster, and stronger, as thom does). A design whose census has unresolved
// candidates is inconclusive (reported and counted, its census not asserted on). The
// output lists every design, its times and boxes, and the slowest ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "census.hpp"
#include "random_designs.hpp"
#include "search/case_analysis.hpp"
#include "search/resolve.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::JointPoint;
using reference::Real;

constexpr std::uint64_t kSeed = 1;
constexpr int kFinished = 28;                 // per family finished within the budget
constexpr int kMaxDesigns = 48;               // per family, at most
constexpr int kMinFinished = 20;              // fewer: thom got much slower, the test weaker
constexpr std::uint64_t kBoxBudget = 250'000;  // per design (cusp + node searches)
constexpr std::size_t kStep = 20'000;               // boxes per ItemRunner::step

// thom's defaults (cusp precision 1e-4, node precision 1e-10), J the torus.
thom::SearchSettings default_settings() {
  thom::SearchSettings s = torus_settings(1e-4, true);
  s.node_precision = 1e-10;
  return s;
}

reference::Design design_of(const random_designs::RandomDesign& r) {
  reference::Design d;
  d.d2 = r.d2, d.d3 = r.d3, d.d4 = r.d4, d.r2 = r.r2, d.r3 = r.r3, d.beta2 = r.beta2, d.beta3 = r.beta3;
  return d;
}

// A serial run of one design with a budget of boxes; what was not searched when the
// budget ran out is kept (pending boxes of each kind).
struct BudgetedRun {
  thom::CaseReport report;
  std::vector<thom::Box<2>> pending_cusp;
  std::vector<thom::Box<4>> pending_ball, pending_pair;
  bool cusps_cut = false, nodes_cut = false;
  std::uint64_t boxes = 0;
  double seconds = 0.0;
};

BudgetedRun run_budgeted(const thom::Parameters& p, const thom::SearchSettings& s, std::uint64_t budget) {
  thom::UpwardRounding up;
  const auto t0 = std::chrono::steady_clock::now();
  BudgetedRun out;
  thom::CaseAnalysis an(p, s);
  std::uint64_t id = 0;
  thom::CaseCollector col;
  auto keep = [&](thom::SearchKind kind, const std::vector<thom::FlatBox>& boxes) {
    for (const thom::FlatBox& b : boxes) {
      if (kind == thom::SearchKind::Cusp) out.pending_cusp.push_back(thom::unflatten<2>(b)), out.cusps_cut = true;
      else if (kind == thom::SearchKind::Node) out.pending_ball.push_back(thom::unflatten<4>(b)), out.nodes_cut = true;
      else if (kind == thom::SearchKind::Pair) out.pending_pair.push_back(thom::unflatten<4>(b)), out.nodes_cut = true;
      else ADD_FAILURE() << "unexpected item kind";
    }
  };
  for (const thom::WorkItem& item : an.initial_items(0, id)) {
    if (out.boxes >= budget) {
      keep(item.kind, item.boxes);
      continue;
    }
    thom::ItemRunner runner(an, item);
    bool done = false;
    while (!(done = runner.step(kStep)))
      if (out.boxes + runner.stats().boxes >= budget) break;
    out.boxes += runner.stats().boxes;
    if (!done) keep(item.kind, runner.pending_boxes());
    col.add(runner.result());
  }
  out.report = col.resolve(an);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// The oracle's node pair (e1, e2) in a box of ball coordinates (m2, m3, r, φ):
// x± = m ± √r·(cos φ, sin φ), in some lift of each point.
bool in_ball_box(const thom::Box<4>& b, const JointPoint& e1, const JointPoint& e2) {
  const Real two_pi = reference::two_pi(), pi = reference::pi();
  std::array<Real, 2> d0;
  for (int i = 0; i < 2; ++i) d0[i] = reference::reduce_angle(e1[i] - e2[i]);
  for (int k2 = -1; k2 <= 1; ++k2)
    for (int k3 = -1; k3 <= 1; ++k3) {
      const Real dx = d0[0] + k2 * two_pi, dy = d0[1] + k3 * two_pi;  // x+ − x− in this lift
      const JointPoint m = {e2[0] + dx / 2, e2[1] + dy / 2};
      const Real r = (dx * dx + dy * dy) / 4;
      const Real phi = atan2(dy, dx);
      if (!contains(b(2), r) || !contains_angles(thom::Box<2>(b(0), b(1)), m)) continue;
      for (int k = -2; k <= 2; ++k)  // φ + kπ: the same pair, possibly swapped
        if (contains(b(3), phi + k * pi)) return true;
    }
  return false;
}

bool in_pair_box(const thom::Box<4>& b, const JointPoint& e1, const JointPoint& e2) {
  const thom::Box<2> a(b(0), b(1)), c(b(2), b(3));
  return (contains_angles(a, e1) && contains_angles(c, e2)) || (contains_angles(a, e2) && contains_angles(c, e1));
}

bool cusp_covered(const BudgetedRun& run, const JointPoint& e) {
  for (const auto& c : run.report.cusps)
    if (contains_angles(c.tight, e)) return true;
  for (const auto& u : run.report.cusp_undecided)
    if (contains_angles(u.box, e)) return true;
  for (const auto& b : run.pending_cusp)
    if (contains_angles(b, e)) return true;
  return false;
}

bool node_covered(const BudgetedRun& run, const JointPoint& e1, const JointPoint& e2) {
  for (const auto& n : run.report.nodes)
    if ((contains_angles(n.first, e1) && contains_angles(n.second, e2)) ||
        (contains_angles(n.first, e2) && contains_angles(n.second, e1)))
      return true;
  for (const auto& u : run.report.node_undecided)
    if (in_ball_box(u.box, e1, e2)) return true;
  for (const auto& b : run.pending_ball)
    if (in_ball_box(b, e1, e2)) return true;
  for (const auto& u : run.report.pair_undecided)
    if (in_pair_box(u.box, e1, e2)) return true;
  for (const auto& b : run.pending_pair)
    if (in_pair_box(b, e1, e2)) return true;
  return false;
}

struct Outcome {
  std::string tag, params;
  double thom_seconds = 0.0, census_seconds = 0.0;
  std::uint64_t boxes = 0;
  bool cusps_proved = false, nodes_proved = false, cut = false, inconclusive = false;
};

Outcome check_design(const random_designs::RandomDesign& rd) {
  const reference::Design d = design_of(rd);
  const std::string label = rd.tag() + " (" + d.describe() + ")";
  SCOPED_TRACE(label);
  Outcome o;
  o.tag = rd.tag(), o.params = d.describe();

  auto t0 = std::chrono::steady_clock::now();
  const reference::Census census = reference::take_census(d, torus_census());
  o.census_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.inconclusive = census.unresolved_cusp_candidates + census.unresolved_node_candidates > 0;

  const BudgetedRun run = run_budgeted(parameters_of(d), default_settings(), kBoxBudget);
  const thom::CaseReport& r = run.report;
  o.thom_seconds = run.seconds, o.boxes = run.boxes, o.cut = run.cusps_cut || run.nodes_cut;
  o.cusps_proved = r.cusps_proved() && !run.cusps_cut;
  o.nodes_proved = r.nodes_proved() && !run.nodes_cut;

  // Certified boxes hold MPFR Newton's root (independent of the census).
  check_cusps(r, d, {}, label);
  check_nodes(r, d, {}, label);

  char line[400];
  std::snprintf(line, sizeof line,
                "%-4s %-62s census %d c %d n%s%s | thom %zu c %zu n, undecided %zu/%zu/%zu%s%s, %7.2f s, %9llu boxes"
                " | census %.2f s\n",
                rd.tag().c_str(), d.describe().c_str(), int(census.cusps.size()), int(census.nodes.size()),
                census.internal_motion.empty() ? "" : " (lines)", o.inconclusive ? " INCONCLUSIVE" : "",
                r.cusps.size(), r.nodes.size(), r.cusp_undecided.size(), r.node_undecided.size(),
                r.pair_undecided.size(), o.cusps_proved && o.nodes_proved ? " proved" : " NOT proved",
                o.cut ? " (budget)" : "", o.thom_seconds, static_cast<unsigned long long>(o.boxes), o.census_seconds);
  std::cout << line << std::flush;
  if (o.inconclusive) {
    std::cout << "     census inconclusive: " << census.unresolved_cusp_candidates << " unresolved cusp and "
              << census.unresolved_node_candidates << " unresolved node candidates: not asserted on\n";
    return o;
  }

  const auto cusps = cusp_points(census);
  const auto nodes = node_pairs(census);
  if (o.cusps_proved) {
    EXPECT_EQ(r.cusps.size(), census.cusps.size()) << "proved cusp count differs from the oracle's";
    check_cusps(r, d, cusps, label);
  } else {
    for (const JointPoint& e : cusps)
      EXPECT_TRUE(cusp_covered(run, e)) << "oracle cusp (" << reference::to_string(e[0], 20) << ", "
                                        << reference::to_string(e[1], 20) << ") lost: in no certified, undecided or pending box";
  }
  if (o.nodes_proved) {
    EXPECT_EQ(r.nodes.size(), census.nodes.size()) << "proved node count differs from the oracle's";
    check_nodes(r, d, nodes, label);
  } else {
    for (const auto& [e1, e2] : nodes)
      EXPECT_TRUE(node_covered(run, e1, e2))
          << "oracle node (" << reference::to_string(e1[0], 20) << ", " << reference::to_string(e1[1], 20) << ") & ("
          << reference::to_string(e2[0], 20) << ", " << reference::to_string(e2[1], 20)
          << ") lost: in no certified, undecided or pending box";
  }
  if (o.cusps_proved && o.nodes_proved) {
    EXPECT_EQ(r.cusps_without_ball_root, 0);
  }
  return o;
}

void run_family(random_designs::Family family) {
  std::vector<Outcome> all;
  int finished = 0;
  for (int i = 0; i < kMaxDesigns && finished < kFinished; ++i) {
    all.push_back(check_design(random_designs::draw_design(family, kSeed, i)));
    finished += all.back().cut ? 0 : 1;
  }
  EXPECT_GE(finished, kMinFinished) << "only " << finished << " of " << all.size()
                                     << " designs finished within the budget of " << kBoxBudget << " boxes";
  int proved = 0, cusps = 0, nodes = 0, cut = 0, inconclusive = 0;
  double thom = 0.0, census = 0.0;
  for (const Outcome& o : all) {
    proved += o.cusps_proved && o.nodes_proved, cusps += o.cusps_proved, nodes += o.nodes_proved;
    cut += o.cut, inconclusive += o.inconclusive, thom += o.thom_seconds, census += o.census_seconds;
  }
  std::cout << "\n" << random_designs::name_of(family) << ", seed " << kSeed << ": " << all.size()
            << " designs; proved: both " << proved << ", cusps " << cusps << ", nodes " << nodes
            << "; budget hit (" << kBoxBudget << " boxes): " << cut << "; census inconclusive: " << inconclusive
            << "; thom " << thom << " s, census " << census << " s\nslowest (thom):\n";
  std::sort(all.begin(), all.end(), [](const Outcome& a, const Outcome& b) { return a.thom_seconds > b.thom_seconds; });
  for (std::size_t i = 0; i < std::min<std::size_t>(5, all.size()); ++i)
    std::cout << "  " << all[i].tag << " " << all[i].params << ": " << all[i].thom_seconds << " s, " << all[i].boxes
              << " boxes" << (all[i].cut ? " (budget)" : "") << "\n";
  ::testing::Test::RecordProperty("proved", proved);
  ::testing::Test::RecordProperty("budget_hit", cut);
  ::testing::Test::RecordProperty("census_inconclusive", inconclusive);
}

TEST(RandomRobots, OrthogonalDesignsAgreeWithTheOracle) { run_family(random_designs::Family::Orthogonal); }

TEST(RandomRobots, GeneralDesignsAgreeWithTheOracle) { run_family(random_designs::Family::General); }

}  // namespace
}  // namespace thom_test
