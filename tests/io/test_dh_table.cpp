// [dh]: a robot as the Denavit–Hartenberg table of its first three joints, converted to
// thom's parameters (io/dh_table.hpp). Checked by
//  - round trips: thom's parameters written as classic and modified tables (also in
//    non-canonical forms: reversed axes, negative lengths, θ offsets), parsed back, give
//    the same parameters (decimals exactly, right angles exactly, other angles within
//    a few ulps of the true value, decided by MPFR);
//  - the tip: composed directly from the table as 4×4 homogeneous matrices (classic and
//    modified formulas written out here, long double) at random joint values, it has
//    the (ρ², z) of the oracle's chain (tests/reference/chain.hpp) and of thom's model at
//    the joint angles the documented map gives;
//  - one error per table thom refuses, naming the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arith/rounding.hpp"
#include "chain.hpp"
#include "decimal_oracle.hpp"
#include "io/job_config.hpp"
#include "model/kinematic_map.hpp"
#include "random_designs.hpp"
#include "real.hpp"

using namespace thom;

namespace {

const std::string kFile = "jobs/dh.cfg";
using LD = long double;
const LD kPiL = 3.141592653589793238462643383279502884L;

JobConfig parse(const std::string& text) { return parse_config(kFile, text); }

void expect_error(const std::string& text, int line, const std::string& key, const std::string& words) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(kFile + ":" + std::to_string(line) + ": key '" + key + "': ", 0), 0u) << msg;
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_EQ(e.key(), key) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

// Every digit of a value (MPFR, 40 significant digits: far below a double's ulp).
std::string digits(const reference::Real& x) { return reference::to_string(x, 40); }

// v (a decimal, or an MPFR value) lies in x, decided by MPFR.
bool holds(const Interval& x, const reference::Real& v) {
  return reference::Real(lo(x)) <= v && v <= reference::Real(hi(x));
}
bool holds(const Interval& x, const std::string& decimal) { return holds(x, reference::parse_real(decimal)); }

void expect_same_decimal(const Interval& x, const std::string& decimal, const std::string& what) {
  const auto [l, h] = samples::mpfr_enclosure(decimal);
  EXPECT_EQ(lo(x), l) << what << " = " << decimal;
  EXPECT_EQ(hi(x), h) << what << " = " << decimal;
}

// ---- round trips

// thom's design as a table. `variant` picks a form: bit 0 the modified convention,
// bit 1 axis 1 reversed (α1 + π), bit 2 a1 < 0 (TransX(−a) = RotZ(π) TransX(a) RotZ(π)),
// bit 3 a2 < 0, bit 4 axis 3 reversed (α2 + π, with r3 and θ3 negated), bit 5 degrees for
// the right angles of an orthogonal design. Angles not multiples of π/2 are written in
// radians with 40 digits.
struct TableText {
  std::string text;
  int z_sign = 1, sign3 = 1;
};

std::string neg(const std::string& decimal) {
  if (decimal == "0") return "0";
  return decimal[0] == '-' ? decimal.substr(1) : "-" + decimal;
}

TableText table_of(const random_designs::RandomDesign& d, int variant) {
  using reference::Real;
  const bool modified = variant & 1, flip1 = variant & 2, neg_a1 = variant & 4, neg_a2 = variant & 8,
             flip3 = variant & 16, degrees = variant & 32;
  const bool orthogonal = d.beta2 == "0" && d.beta3 == "0";
  const Real pi = reference::pi();
  // α1 = π/2 − β2 (+ π for a reversed axis 1), α2 = β3 − π/2 (+ π for a reversed axis 3);
  // a right angle (β = 0) as k quarter turns, written exactly.
  struct Alpha {
    bool exact;
    int k;
    Real value;
  };
  Alpha alpha1{d.beta2 == "0", flip1 ? 3 : 1, pi / 2 - reference::parse_real(d.beta2) + (flip1 ? pi : Real(0))};
  Alpha alpha2{d.beta3 == "0", flip3 ? 1 : -1, reference::parse_real(d.beta3) - pi / 2 + (flip3 ? pi : Real(0))};
  std::string a1 = d.d2, a2 = d.d3, r3 = flip3 ? neg(d.r3) : d.r3;
  TableText t;
  t.z_sign = flip1 ? -1 : 1;
  t.sign3 = flip3 ? -1 : 1;
  // a1 < 0: α1 → −α1 and q2 = θ2 − π. a2 < 0: α2 → −α2, q2 = θ2 − π, q3 = θ3 − π.
  int off2 = 0, off3 = 0;
  if (neg_a1) a1 = neg(a1), alpha1.k = -alpha1.k, alpha1.value = -alpha1.value, off2 -= 2;
  if (neg_a2) a2 = neg(a2), alpha2.k = -alpha2.k, alpha2.value = -alpha2.value, off2 -= 2, off3 -= 2;
  const bool in_degrees = orthogonal && degrees;
  auto angle = [&](const Alpha& a) -> std::string {
    if (!a.exact) return digits(a.value);
    return in_degrees ? std::to_string(a.k * 90) : std::to_string(a.k) + "*pi/2";
  };
  const std::string off2_text = off2 == 0 ? "0" : "-pi";
  const std::string off3_text = off3 == 0 ? "0" : "-pi";
  std::ostringstream s;
  s << "[dh]\nconvention = " << (modified ? "modified" : "classic") << "\n";
  if (in_degrees) s << "angles = degrees\n";
  const std::string pi_off2 = in_degrees ? (off2 == 0 ? "0" : "-180") : off2_text;
  const std::string pi_off3 = in_degrees ? (off3 == 0 ? "0" : "-180") : off3_text;
  // θ offsets (−π with a negative length) only exercise the parsing here; the map they
  // give is checked against the matrices in TheTipComposedFromTheTableIsThomsTip.
  if (!modified) {
    s << "joint1 = " << a1 << ", " << angle(alpha1) << ", 0.25, 0.5\n";
    s << "joint2 = " << a2 << ", " << angle(alpha2) << ", " << neg(d.r2) << ", " << pi_off2 << "\n";
    s << "joint3 = " << d.d4 << ", 0, " << r3 << ", " << pi_off3 << "\n";
  } else {
    s << "joint1 = 0.3, 0.7, 0.25, 0.5\n";  // a0, α0: where axis 1 is; nothing else
    s << "joint2 = " << a1 << ", " << angle(alpha1) << ", " << neg(d.r2) << ", " << pi_off2 << "\n";
    s << "joint3 = " << a2 << ", " << angle(alpha2) << ", " << r3 << ", " << pi_off3 << "\n";
    s << "tip = " << d.d4 << ", 0, 0\n";
  }
  t.text = s.str();
  return t;
}

TEST(DhTable, RoundTripsGiveThomsParametersBack) {
  int checked = 0;
  for (auto family : {random_designs::Family::Orthogonal, random_designs::Family::General})
    for (std::uint64_t i = 0; i < 40; ++i) {
      const random_designs::RandomDesign d = random_designs::draw_design(family, 5, i);
      for (int variant = 0; variant < 64; variant += (i % 7) + 1) {
        const TableText t = table_of(d, variant);
        SCOPED_TRACE(d.describe() + "\n" + t.text);
        const JobConfig c = parse(t.text);
        ASSERT_TRUE(c.dh.has_value());
        const Parameters& p = c.manipulator;
        expect_same_decimal(p.d2, d.d2, "d2");
        expect_same_decimal(p.d3, d.d3, "d3");
        expect_same_decimal(p.d4, d.d4, "d4");
        expect_same_decimal(p.r2, d.r2, "r2");
        expect_same_decimal(p.r3, d.r3, "r3");
        for (const auto& [x, v, name] : {std::tuple{p.beta2, d.beta2, "beta2"}, std::tuple{p.beta3, d.beta3, "beta3"}}) {
          EXPECT_TRUE(holds(x, v)) << name << " = " << v << " not in [" << lo(x) << ", " << hi(x) << "]";
          EXPECT_LE(width(x), 4e-15) << name;
          if (v == std::string("0")) {
            EXPECT_TRUE(lo(x) == 0.0 && hi(x) == 0.0) << name << " not exactly 0";
          }
        }
        const DhJointMap& m = c.dh->conversion.map;
        EXPECT_EQ(m.z_sign, t.z_sign);
        EXPECT_EQ(m.sign3, t.sign3);
        expect_same_decimal(m.z_shift, "0.25", "z shift");
        ++checked;
      }
    }
  EXPECT_GT(checked, 500);
}

TEST(DhTable, OrthogonalRightAnglesAreExactInDegreesAndAsMultiplesOfPi) {
  const std::string rows = "joint1 = 1, 90, 0, 0\njoint2 = 1.5, -90, -0.5, 0\njoint3 = 0.7, 0, 0, 0\n";
  const JobConfig deg = parse("[dh]\nconvention = classic\nangles = degrees\n" + rows);
  const JobConfig rad = parse("[dh]\nconvention = classic\njoint1 = 1, pi/2, 0, 0\njoint2 = 1.5, -pi/2, -0.5, 0\n"
                              "joint3 = 0.7, 0, 0, 0\n");
  const JobConfig direct = parse("[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n");  // case e
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(lo(deg.manipulator[i]), lo(direct.manipulator[i])) << Parameters::kNames[i];
    EXPECT_EQ(hi(deg.manipulator[i]), hi(direct.manipulator[i])) << Parameters::kNames[i];
    EXPECT_EQ(lo(rad.manipulator[i]), lo(direct.manipulator[i])) << Parameters::kNames[i];
    EXPECT_EQ(hi(rad.manipulator[i]), hi(direct.manipulator[i])) << Parameters::kNames[i];
  }
  // 270° and −3·pi/2 are the same right angle as 90°; α = 180 + 90 reverses axis 1.
  const JobConfig other = parse("[dh]\nconvention = classic\nangles = degrees\njoint1 = 1, -270, 0, 0\n"
                                "joint2 = 1.5, 270, -0.5, 0\njoint3 = 0.7, 0, 0, 0\n");
  for (int i = 0; i < 7; ++i) EXPECT_EQ(lo(other.manipulator[i]), lo(direct.manipulator[i])) << Parameters::kNames[i];
  EXPECT_EQ(other.dh->conversion.map.z_sign, 1);
  const JobConfig flipped = parse("[dh]\nconvention = classic\nangles = degrees\njoint1 = 1, -90, 0, 0\n"
                                  "joint2 = 1.5, 90, -0.5, 0\njoint3 = 0.7, 0, 0, 0\n");
  for (int i = 0; i < 7; ++i) EXPECT_EQ(hi(flipped.manipulator[i]), hi(direct.manipulator[i])) << Parameters::kNames[i];
  EXPECT_EQ(flipped.dh->conversion.map.z_sign, -1);
  EXPECT_EQ(flipped.dh->conversion.map.sign3, -1);
  // Intervals: a tolerance on a length stays that interval; on an angle it is converted.
  const JobConfig tol = parse("[dh]\nconvention = classic\nangles = degrees\njoint1 = 1, [89, 91], 0, 0\n"
                              "joint2 = [1.4, 1.6], -90, -0.5, 0\njoint3 = 0.7, 0, 0, 0\n");
  EXPECT_EQ(lo(tol.manipulator.d3), 1.4);
  EXPECT_TRUE(holds(tol.manipulator.beta2, reference::pi() / 180) && holds(tol.manipulator.beta2, -reference::pi() / 180));
  EXPECT_LT(width(tol.manipulator.beta2), 2 * 3.1415926535897932 / 180 + 1e-12);
}

// ---- the tip, composed directly from the table

// Classic: T = RotZ(θ) TransZ(d) TransX(a) RotX(α), written out.
using M4 = std::array<std::array<LD, 4>, 4>;
M4 classic_matrix(LD a, LD alpha, LD d, LD theta) {
  const LD ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  return {{{ct, -st * ca, st * sa, a * ct}, {st, ct * ca, -ct * sa, a * st}, {0, sa, ca, d}, {0, 0, 0, 1}}};
}
// Modified (Craig): T = RotX(α) TransX(a) RotZ(θ) TransZ(d), written out.
M4 modified_matrix(LD a, LD alpha, LD d, LD theta) {
  const LD ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  return {{{ct, -st, 0, a}, {st * ca, ct * ca, -sa, -sa * d}, {st * sa, ct * sa, ca, ca * d}, {0, 0, 0, 1}}};
}
M4 product(const M4& x, const M4& y) {
  M4 z{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) z[i][j] += x[i][k] * y[k][j];
  return z;
}
std::array<LD, 3> transform(const M4& m, const std::array<LD, 3>& p) {
  std::array<LD, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return out;
}

struct RandomTable {
  std::string text;
  bool modified = false;
  std::array<std::array<LD, 4>, 3> rows;  // a, α (radians), d, θ offset
  std::array<LD, 3> tip;
};

// A random table: lengths on a grid of 1/8 (exact decimals and doubles), angles a random
// right angle (exact, half the time) or a decimal in radians.
RandomTable random_table(std::mt19937_64& rng, bool modified) {
  std::uniform_int_distribution<int> len(-16, 16), quarter(-4, 4), coin(0, 1);
  std::uniform_real_distribution<double> ang(-3.0, 3.0);
  RandomTable t;
  t.modified = modified;
  std::ostringstream s;
  s.precision(17);
  s << "[dh]\nconvention = " << (modified ? "modified" : "classic") << "\n";
  auto angle = [&](LD& value) {
    if (coin(rng)) {
      const int k = quarter(rng);
      value = k * kPiL / 2;
      return std::to_string(k) + "*pi/2";
    }
    char buf[32];  // six digits after the point, read by both sides as that decimal
    std::snprintf(buf, sizeof buf, "%.6f", ang(rng));
    value = std::strtold(buf, nullptr);
    return std::string(buf);
  };
  for (int j = 0; j < 3; ++j) {
    auto& r = t.rows[j];
    r[0] = len(rng) / 8.0L, r[2] = len(rng) / 8.0L;
    // Keep away from the refused structures: nonzero a for the two links.
    if (r[0] == 0) r[0] = 0.625L;
    const std::string al = angle(r[1]), th = angle(r[3]);
    s << "joint" << j + 1 << " = " << static_cast<double>(r[0]) << ", " << al << ", " << static_cast<double>(r[2])
      << ", " << th << "\n";
  }
  for (int i = 0; i < 3; ++i) t.tip[i] = len(rng) / 8.0L;
  if (t.tip[0] == 0 && t.tip[1] == 0) t.tip[0] = 0.375L;  // the tip off axis 3 in both conventions
  s << "tip = " << static_cast<double>(t.tip[0]) << ", " << static_cast<double>(t.tip[1]) << ", "
    << static_cast<double>(t.tip[2]) << "\n";
  t.text = s.str();
  return t;
}

// (ρ², h): distance² from joint axis 1 and coordinate along it, from the matrices.
std::array<LD, 2> table_tip(const RandomTable& t, const std::array<LD, 3>& q) {
  M4 m = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  for (int j = 0; j < 3; ++j) {
    const auto& r = t.rows[j];
    m = product(m, t.modified ? modified_matrix(r[0], r[1], r[2], q[j] + r[3]) : classic_matrix(r[0], r[1], r[2], q[j] + r[3]));
  }
  std::array<LD, 3> p = transform(m, t.tip);
  if (t.modified) {
    // Axis 1 is the z axis of RotX(α0) TransX(a0): p in that frame.
    const LD a0 = t.rows[0][0], c = std::cos(t.rows[0][1]), s = std::sin(t.rows[0][1]);
    const LD x = p[0] - a0, y = c * p[1] + s * p[2], z = -s * p[1] + c * p[2];
    p = {x, y, z};
  }
  return {p[0] * p[0] + p[1] * p[1], p[2]};
}

TEST(DhTable, TheTipComposedFromTheTableIsThomsTip) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> joint(-3.14, 3.14);
  int checked = 0, refused = 0;
  for (int n = 0; n < 300; ++n) {
    const RandomTable t = random_table(rng, n % 2 == 1);
    SCOPED_TRACE(t.text);
    JobConfig c;
    try {
      c = parse(t.text);
    } catch (const ConfigError& e) {
      // Only the documented refusal these rows can meet: the tip on axis 3 (a3 = −x).
      const std::string msg = e.what();
      EXPECT_NE(msg.find("on joint axis 3"), std::string::npos) << msg;
      ++refused;
      continue;
    }
    const Parameters& p = c.manipulator;
    const DhJointMap& m = c.dh->conversion.map;
    // Canonical form: d2, d3 ≥ 0, d4 > 0, β ∈ [−π/2, π/2].
    EXPECT_GE(lo(p.d2), 0.0);
    EXPECT_GE(lo(p.d3), 0.0);
    EXPECT_GT(lo(p.d4), 0.0);
    for (const Interval& b : {p.beta2, p.beta3}) EXPECT_LE(mag(b), 1.5707963267948968);
    reference::DesignValues<LD> v = {static_cast<LD>(mid(p.d2)), static_cast<LD>(mid(p.d3)), static_cast<LD>(mid(p.d4)),
                                     static_cast<LD>(mid(p.r2)), static_cast<LD>(mid(p.r3)), static_cast<LD>(mid(p.beta2)),
                                     static_cast<LD>(mid(p.beta3))};
    UpwardRounding up;
    const KinematicMap model(p);
    for (int k = 0; k < 5; ++k) {
      const std::array<LD, 3> q = {joint(rng), joint(rng), joint(rng)};
      const std::array<LD, 2> direct = table_tip(t, q);
      const LD theta2 = q[1] + static_cast<LD>(mid(m.offset2.value()));
      const LD theta3 = m.sign3 * q[2] + static_cast<LD>(mid(m.offset3.value()));
      const auto tip = reference::tip(v, std::cos(theta2), std::sin(theta2), std::cos(theta3), std::sin(theta3));
      const LD rho2 = tip[0] * tip[0] + tip[1] * tip[1];
      const LD z = m.z_sign * (direct[1] - static_cast<LD>(mid(m.z_shift)));
      const LD scale = 1 + std::abs(direct[0]);
      EXPECT_NEAR(static_cast<double>(rho2), static_cast<double>(direct[0]), 1e-12 * static_cast<double>(scale)) << "rho^2";
      EXPECT_NEAR(static_cast<double>(tip[2]), static_cast<double>(z), 1e-12 * static_cast<double>(scale)) << "z";
      // thom's own model encloses it at the double nearest θ (slack for that rounding).
      const Interval f0 = model.f(0).at(static_cast<double>(theta2), static_cast<double>(theta3));
      const Interval f1 = model.f(1).at(static_cast<double>(theta2), static_cast<double>(theta3));
      EXPECT_LE(lo(f0) - 1e-12 * scale, direct[0]);
      EXPECT_GE(hi(f0) + 1e-12 * scale, direct[0]);
      EXPECT_LE(lo(f1) - 1e-12 * scale, z);
      EXPECT_GE(hi(f1) + 1e-12 * scale, z);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1200);
  EXPECT_LT(refused, 30);
}

// ---- what thom refuses

const std::string kRows = "joint1 = 1, 90, 0, 0\njoint2 = 1.5, -90, -0.5, 0\njoint3 = 0.7, 0, 0, 0\n";

TEST(DhTableError, WithManipulator) {
  expect_error("[manipulator]\nd2 = 1\n[dh]\nconvention = classic\nangles = degrees\n" + kRows, 3, "[dh]",
               "[manipulator] and [dh] both give the robot");
  expect_error("[dh]\nconvention = classic\nangles = degrees\n" + kRows + "[manipulator]\nd2 = 1\n", 7,
               "[manipulator]", "both give the robot");
}

TEST(DhTableError, WithASweep) {
  expect_error("[dh]\nconvention = classic\nangles = degrees\n" + kRows + "[sweep]\nd3 = [1, 2] / 4\n", 1, "[dh]",
               "cannot be combined");
}

TEST(DhTableError, MissingOrBadConvention) {
  expect_error("[dh]\nangles = degrees\n" + kRows, 1, "convention", "missing");
  expect_error("[dh]\nconvention = craig\n" + kRows, 2, "convention", "expected 'classic'");
  expect_error("[dh]\nconvention = classic\nangles = grad\n" + kRows, 3, "angles", "expected 'radians' or 'degrees'");
}

TEST(DhTableError, Rows) {
  expect_error("[dh]\nconvention = classic\njoint1 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n", 1, "joint2", "missing");
  expect_error("[dh]\nconvention = classic\njoint1 = 1, 0, 0\njoint2 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n", 3,
               "joint1", "expected 4 values");
  expect_error("[dh]\nconvention = classic\njoint1 = 1, 0, x, 0\njoint2 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n", 3,
               "joint1", "bad number");
  expect_error("[dh]\nconvention = classic\nangles = degrees\njoint1 = 1, pi/2, 0, 0\njoint2 = 1, 0, 0, 0\n"
               "joint3 = 1, 0, 0, 0\n",
               4, "joint1", "pi is for angles = radians");
  expect_error("[dh]\nconvention = classic\njoint1 = 1, [2, 1], 0, 0\njoint2 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n", 3,
               "joint1", "reversed interval");
  expect_error("[dh]\nconvention = classic\njoint4 = 1, 0, 0, 0\n", 3, "joint4", "unknown key in [dh]");
  expect_error("[dh]\nconvention = classic\ntip = 1, 2\njoint1 = 1, 0, 0, 0\njoint2 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n",
               3, "tip", "expected 3 values");
}

TEST(DhTableError, StructuresThomCannotSearch) {
  // The modified convention without a tool point: the tip on axis 3.
  expect_error("[dh]\nconvention = modified\njoint1 = 0, 0, 0, 0\njoint2 = 1, pi/2, 0, 0\njoint3 = 1, -pi/2, 0, 0\n",
               1, "tip", "on joint axis 3");
  // Classic with a3 = 0 and the tip on axis 3 (z only), also as an interval around it.
  expect_error("[dh]\nconvention = classic\njoint1 = 1, pi/2, 0, 0\njoint2 = 1, -pi/2, 0, 0\njoint3 = 0, 0, 0, 0\n"
               "tip = 0, 0, 0.5\n",
               6, "tip", "on joint axis 3");
  expect_error("[dh]\nconvention = classic\njoint1 = 1, pi/2, 0, 0\njoint2 = 1, -pi/2, 0, 0\njoint3 = [-0.1, 0.1], 0, 0, 0\n",
               1, "tip", "on joint axis 3");
  // Axes 1 and 2 the same line (a1 = 0, α1 = 0 or π); axes 2 and 3 likewise.
  expect_error("[dh]\nconvention = classic\njoint1 = 0, pi, 0.4, 0\njoint2 = 1, 0, 0, 0\njoint3 = 1, 0, 0, 0\n", 3,
               "joint1", "axes 1 and 2 may be the same line");
  expect_error("[dh]\nconvention = modified\njoint1 = 0, 0, 0, 0\njoint2 = 1, 0.3, 0, 0\njoint3 = 0, 0, 1, 0\n"
               "tip = 1, 0, 0\n",
               5, "joint3", "axes 2 and 3 may be the same line");
  expect_error("[dh]\nconvention = classic\nangles = degrees\njoint1 = 1, 90, 0, 0\njoint2 = [-0.01, 0.01], [-1, 1], 0, 0\n"
               "joint3 = 1, 0, 0, 0\n",
               5, "joint2", "axes 2 and 3 may be the same line");
}

// ---- the example of jobs/cases: a PUMA 560's positioning structure

TEST(DhTable, Puma560) {
  const JobConfig c = load_config(THOM_SOURCE_DIR "/jobs/cases/puma560_dh.cfg");
  const Parameters& p = c.manipulator;
  // Axes 1, 2 intersect (a1 = 0) and are orthogonal; axes 2, 3 parallel (β3 = π/2);
  // the wrist centre at (a3, 0, 0) + d4 along z3 of frame 3, i.e. at distance
  // √(a3² + d4²) from axis 3, offset d3 along it.
  EXPECT_EQ(lo(p.d2), 0.0);
  EXPECT_EQ(hi(p.d2), 0.0);
  expect_same_decimal(p.d3, "0.4318", "d3");
  EXPECT_TRUE(holds(p.d4, sqrt(reference::parse_real("0.0203") * reference::parse_real("0.0203") +
                               reference::parse_real("0.4318") * reference::parse_real("0.4318"))));
  EXPECT_LT(width(p.d4), 1e-15);
  EXPECT_EQ(lo(p.r2), 0.0);
  EXPECT_EQ(hi(p.r2), 0.0);
  expect_same_decimal(p.r3, "0.15005", "r3");
  EXPECT_EQ(lo(p.beta2), 0.0);
  EXPECT_EQ(hi(p.beta2), 0.0);
  EXPECT_TRUE(holds(p.beta3, reference::pi() / 2));
  EXPECT_LT(width(p.beta3), 1e-15);
}

}  // namespace
