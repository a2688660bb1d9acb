#include "thom_oracle.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "arith/decimal.hpp"
#include "search/case_analysis.hpp"

namespace thom_test {

using reference::Real;

thom::Interval decimal(const std::string& text) {
  const auto v = thom::parse_decimal(text);
  if (!v) throw std::invalid_argument("not a decimal: " + text);
  return *v;
}

thom::Interval decimal_hull(const std::string& lo, const std::string& hi) {
  return thom::hull(decimal(lo), decimal(hi));
}

thom::Parameters parameters_of(const reference::Design& d) {
  thom::Parameters p;
  p.d2 = decimal(d.d2), p.d3 = decimal(d.d3), p.d4 = decimal(d.d4), p.r2 = decimal(d.r2);
  p.r3 = decimal(d.r3), p.beta2 = decimal(d.beta2), p.beta3 = decimal(d.beta3);
  return p;
}

thom::SearchSettings paper_settings(double cusp_precision, bool nodes) {
  thom::SearchSettings s;
  s.theta2 = s.theta3 = decimal_hull("-3.1415", "3.1415");
  s.cusp_precision = cusp_precision;
  s.node_precision = 2.5e-10;
  s.search_nodes = nodes;
  return s;
}

namespace {
const char* const kPi = "3.14159265358979323846264338327950288";
}  // namespace

thom::SearchSettings torus_settings(double cusp_precision, bool nodes) {
  thom::SearchSettings s = paper_settings(cusp_precision, nodes);
  s.theta2 = s.theta3 = decimal_hull(std::string("-") + kPi, kPi);
  return s;
}

reference::CensusOptions torus_census() {
  reference::CensusOptions o;
  o.joints.lo2 = o.joints.lo3 = std::string("-") + kPi;
  o.joints.hi2 = o.joints.hi3 = kPi;
  return o;
}

bool contains(const thom::Interval& x, const Real& v) {
  return Real(thom::lo(x)) <= v && v <= Real(thom::hi(x));
}

bool contains_angles(const thom::Box<2>& b, const reference::JointPoint& t) {
  for (int i = 0; i < 2; ++i) {
    bool in = false;
    for (int k = -1; k <= 1 && !in; ++k) in = contains(b(i), t[i] + k * reference::two_pi());
    if (!in) return false;
  }
  return true;
}

reference::JointPoint midpoint_of(const thom::Box<2>& b) {
  return {Real(thom::mid(b(0))), Real(thom::mid(b(1)))};
}

thom::CaseReport run_case(const thom::Parameters& p, const thom::SearchSettings& s,
                          double* seconds) {
  thom::UpwardRounding up;  // thom's arithmetic needs it; MPFR does not care
  const auto t0 = std::chrono::steady_clock::now();
  thom::CaseAnalysis an(p, s);
  std::uint64_t id = 0;
  thom::CaseCollector col;
  for (auto& item : an.initial_items(0, id)) col.add(an.run(item));
  thom::CaseReport r = col.resolve(an);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string describe(const thom::Box<2>& b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g] x [%.17g, %.17g]", thom::lo(b(0)), thom::hi(b(0)),
                thom::lo(b(1)), thom::hi(b(1)));
  return buf;
}

std::string exact(double v) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.60g", v);
  return buf;
}

std::string* tolerance_field(reference::Design& d, int i) {
  std::string* f[4] = {&d.d2, &d.d3, &d.d4, &d.r2};
  return f[i];
}

std::string shifted(const std::string& v, int sign) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", std::stod(v) + sign * 0.005);
  return buf;
}

thom::Parameters tolerance_box(const reference::Design& nominal) {
  thom::Parameters p = parameters_of(nominal);
  reference::Design d = nominal;
  thom::Interval* q[4] = {&p.d2, &p.d3, &p.d4, &p.r2};
  for (int i = 0; i < 4; ++i)
    *q[i] = decimal_hull(shifted(*tolerance_field(d, i), -1), shifted(*tolerance_field(d, i), +1));
  return p;
}

}  // namespace thom_test
