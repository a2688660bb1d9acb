#include <cstdio>
#include "search/resolve.hpp"
#include "arith/decimal.hpp"
using namespace thom;
int main(int argc, char** argv) {
  Parameters p;
  auto D = [](const char* s) { return *parse_decimal(s); };
  char c = argc > 1 ? argv[1][0] : 'a';
  if (c == 'a') { p.d2 = D("1"); p.d3 = D("2"); p.d4 = D("1.5"); p.r2 = D("1"); }
  if (c == 'e') { p.d2 = D("1"); p.d3 = D("1.5"); p.d4 = D("0.7"); p.r2 = D("0.5"); }
  if (c == 'd') { p.d2 = D("1"); p.d3 = D("0.7"); p.d4 = D("0.3"); p.r2 = D("0.2"); }
  if (c == 'f') { p.d2 = D("1"); p.d3 = D("0.5"); p.d4 = D("1.3"); p.r2 = D("0.2"); }
  if (c == 'b') { p.d2 = D("1"); p.d3 = D("2"); p.d4 = D("1.5"); p.r2 = D("1"); p.r3 = D("0.5"); }
  SearchSettings s;
  s.theta2 = Interval(lo(D("-3.1415")), hi(D("3.1415")));
  s.theta3 = s.theta2;
  if (c == 'f') s.cusp_precision = 1e-3;
  if (argc > 2) s.search_nodes = argv[2][0] == '1';
  CaseAnalysis an(p, s);
  std::uint64_t id = 0;
  auto items = an.initial_items(0, id);
  CaseCollector col;
  for (auto& it : items) col.add(an.run(it));
  CaseReport r = col.resolve(an);
  std::printf("lines %zu, cusps %zu (undecided %zu) nodes %zu (undecided %zu)\n", an.internal_motion().lines.size(),
              r.cusps.size(), r.cusp_undecided.size(), r.nodes.size(), r.node_undecided.size());
  std::printf("cusp boxes %lu newton %lu  time %.3f | node boxes %lu newton %lu time %.3f  ball@cusps %d missing %d\n",
              r.cusp_stats.boxes, r.cusp_stats.newton_calls, r.cusp_seconds, r.node_stats.boxes,
              r.node_stats.newton_calls, r.node_seconds, r.ball_roots_at_cusps, r.cusps_without_ball_root);
  for (auto& cu : r.cusps) std::printf(" cusp %.15f %.15f  w %.2e\n", mid(cu.tight(0)), mid(cu.tight(1)), width(cu.tight(0)));
  for (auto& n : r.nodes) std::printf(" node (%.12f %.12f) (%.12f %.12f)\n", mid(n.first(0)), mid(n.first(1)), mid(n.second(0)), mid(n.second(1)));
  for (auto& u : r.node_undecided) std::printf(" undecided node why %d: m %.6f %.6f r %.3e phi %.6f w %.2e\n", (int)u.why, mid(u.box(0)), mid(u.box(1)), mid(u.box(2)), mid(u.box(3)), max_width<4>(u.box));
  for (auto& u : r.cusp_undecided) std::printf(" undecided cusp why %d: %.6f %.6f w %.2e\n", (int)u.why, mid(u.box(0)), mid(u.box(1)), max_width<2>(u.box));
}
