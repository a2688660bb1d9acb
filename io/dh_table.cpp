#include "io/dh_table.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>

#include "arith/constants.hpp"
#include "arith/decimal.hpp"
#include "arith/rounding.hpp"
#include "arith/sincos.hpp"

namespace thom {
namespace {

int mod4(int k) { return ((k % 4) + 4) % 4; }

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool is_exact_zero(const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; }

// The number n of half turns to take off an angle so that it lies in [0, π), or in
// (−π, 0] when `upper_closed` (for an angle that is not exact, approximately: the
// choice only has to be a valid one).
int half_turns_to_reduce(const DhAngle& a, bool upper_closed) {
  if (a.exact()) {  // k right angles: n = floor(k/2), or ceil(k/2)
    const int k = a.quarter_turns;
    const int floor_half = (k >= 0) ? k / 2 : -((-k + 1) / 2);
    return upper_closed ? -((k <= 0) ? (-k) / 2 : -((k + 1) / 2)) : floor_half;
  }
  const double v = a.approx() / kPi;
  return upper_closed ? static_cast<int>(std::ceil(v)) : static_cast<int>(std::floor(v));
}

}  // namespace

Interval DhAngle::value() const { return Interval(quarter_turns) * half_pi_interval() + rest; }

Interval DhAngle::cos() const {
  if (exact()) {
    static constexpr double c[4] = {1.0, 0.0, -1.0, 0.0};
    return Interval(c[mod4(quarter_turns)]);
  }
  // cos(kπ/2 + r) = cos r, −sin r, −cos r, sin r.
  const SinCos sc = sincos(rest);
  switch (mod4(quarter_turns)) {
    case 0: return sc.cos;
    case 1: return -sc.sin;
    case 2: return -sc.cos;
    default: return sc.sin;
  }
}

Interval DhAngle::sin() const {
  if (exact()) {
    static constexpr double s[4] = {0.0, 1.0, 0.0, -1.0};
    return Interval(s[mod4(quarter_turns)]);
  }
  // sin(kπ/2 + r) = sin r, cos r, −sin r, −cos r.
  const SinCos sc = sincos(rest);
  switch (mod4(quarter_turns)) {
    case 0: return sc.sin;
    case 1: return sc.cos;
    case 2: return -sc.sin;
    default: return -sc.cos;
  }
}

double DhAngle::approx() const { return quarter_turns * 1.5707963267948966 + mid(rest); }

DhAngle DhAngle::operator-() const { return {-quarter_turns, -rest}; }

DhAngle DhAngle::operator+(const DhAngle& o) const {
  return {quarter_turns + o.quarter_turns, exact() ? o.rest : o.exact() ? rest : rest + o.rest};
}

Interval DhJointMap::q2_of(const Interval& theta2) const { return theta2 - offset2.value(); }

Interval DhJointMap::q3_of(const Interval& theta3) const {
  const Interval q = theta3 - offset3.value();
  return sign3 > 0 ? q : -q;
}

Interval DhJointMap::h_of(const Interval& z) const { return (z_sign > 0 ? z : -z) + z_shift; }

DhConversion convert_dh(const DhTable& t) {
  UpwardRounding up;
  const bool classic = t.convention == DhConvention::Classic;
  const DhRow& row1 = t.joints[0];
  const DhRow& row2 = t.joints[1];
  const DhRow& row3 = t.joints[2];
  // The rows holding the two links (axis 1 → 2, axis 2 → 3), and their keys for errors.
  const DhRow& link12 = classic ? row1 : row2;
  const DhRow& link23 = classic ? row2 : row3;
  const std::string key12 = classic ? "joint1" : "joint2", key23 = classic ? "joint2" : "joint3";

  DhAngle alpha2 = link12.alpha, alpha3 = link23.alpha;
  Interval d2 = link12.a, d3 = link23.a;
  const Interval r2 = -row2.d;
  DhJointMap m;
  m.z_shift = row1.d;
  m.offset2 = row2.theta;

  // w: the tool point in the frame of joint 3 after its rotation, before TransZ(d3).
  Interval wx, wy, wz;
  if (classic) {
    const Interval c = row3.alpha.cos(), s = row3.alpha.sin();
    wx = row3.a + t.tip[0];
    wy = (is_exact_zero(t.tip[1]) ? Interval(0.0) : c * t.tip[1]) - (is_exact_zero(t.tip[2]) ? Interval(0.0) : s * t.tip[2]);
    wz = row3.d + (is_exact_zero(t.tip[1]) ? Interval(0.0) : s * t.tip[1]) + (is_exact_zero(t.tip[2]) ? Interval(0.0) : c * t.tip[2]);
  } else {
    wx = t.tip[0], wy = t.tip[1], wz = row3.d + t.tip[2];
  }
  // ρ = |(wx, wy)| and φ its direction.
  Interval d4;
  DhAngle phi;
  if (is_exact_zero(wy) || is_exact_zero(wx)) {
    const Interval& v = is_exact_zero(wy) ? wx : wy;
    if (contains_zero(v))
      throw DhError("tip", "the tip may lie on joint axis 3 (no distance from it): theta3 would not move it");
    d4 = abs(v);
    const bool negative = hi(v) < 0.0;
    phi = DhAngle::right_angles(is_exact_zero(wy) ? (negative ? 2 : 0) : (negative ? -1 : 1));
  } else {
    d4 = sqrt_nonneg(sqr(wx) + sqr(wy));
    if (!(lo(d4) > 0.0))
      throw DhError("tip", "the tip may lie on joint axis 3 (no distance from it): theta3 would not move it");
    // φ0 ≈ atan2(wy, wx); then sin(φ − φ0) = (wy cos φ0 − wx sin φ0)/ρ encloses the
    // error, cos(φ − φ0) > 0 is checked, and |asin s| ≤ 1.05·|s| for |s| ≤ 1/2.
    const double phi0 = std::atan2(mid(wy), mid(wx));
    const SinCos sc = sincos_point(phi0);
    const Interval s = (wy * sc.cos - wx * sc.sin) / d4;
    const Interval c = wx * sc.cos + wy * sc.sin;
    const double e = mag(s);
    if (lo(c) > 0.0 && e <= 0.5)
      phi = {0, Interval(phi0) + symmetric(hi(Interval(1.05) * Interval(e)))};
    else
      phi = {0, Interval(phi0) + symmetric(kPiUp)};  // a wide tip box: any direction
  }
  m.offset3 = row3.theta + phi;

  // Degenerate structures: two consecutive axes the same line.
  auto may_be_multiple_of_pi = [](const DhAngle& a) {
    return contains_zero(a.sin());
  };
  if (contains_zero(d2) && may_be_multiple_of_pi(alpha2))
    throw DhError(key12, "joint axes 1 and 2 may be the same line (a = 0 and alpha a multiple of pi): joint 2 would not move the tip relative to axis 1");
  if (contains_zero(d3) && may_be_multiple_of_pi(alpha3))
    throw DhError(key23, "joint axes 2 and 3 may be the same line (a = 0 and alpha a multiple of pi): the structure is no 3R");

  // Normalisation (see the header): lengths d2, d3 ≥ 0, then β2, β3 ∈ (−π/2, π/2].
  if (hi(d2) < 0.0) {
    d2 = -d2, alpha2 = -alpha2;
    m.offset2 = m.offset2 + DhAngle::right_angles(2);
  }
  if (hi(d3) < 0.0) {
    d3 = -d3, alpha3 = -alpha3;
    m.offset2 = m.offset2 + DhAngle::right_angles(2);
    m.offset3 = m.offset3 + DhAngle::right_angles(2);
  }
  Interval r3 = wz;
  {  // α2' into [0, π): each half turn reverses the base axis (z → −z).
    const int n = half_turns_to_reduce(alpha2, false);
    alpha2 = alpha2 + DhAngle::right_angles(-2 * n);
    if (n % 2 != 0) m.z_sign = -1;
  }
  {  // α3' into (−π, 0]: each half turn reverses axis 3 (θ3 → −θ3, r3 → −r3).
    const int n = half_turns_to_reduce(alpha3, true);
    alpha3 = alpha3 + DhAngle::right_angles(-2 * n);
    if (n % 2 != 0) {
      m.sign3 = -1;
      m.offset3 = -m.offset3;
      r3 = -r3;
    }
  }
  // β2 = π/2 − α2', β3 = α3' + π/2.
  const DhAngle beta2 = DhAngle::right_angles(1) + (-alpha2);
  const DhAngle beta3 = alpha3 + DhAngle::right_angles(1);
  // −0 as 0 (the same number; printed and stored as 0).
  auto canonical = [](const Interval& x) {
    return Interval(lo(x) == 0.0 ? 0.0 : lo(x), hi(x) == 0.0 ? 0.0 : hi(x), true);
  };
  DhConversion out;
  out.parameters.d2 = canonical(d2), out.parameters.d3 = canonical(d3), out.parameters.d4 = canonical(d4);
  out.parameters.r2 = canonical(r2), out.parameters.r3 = canonical(r3);
  out.parameters.beta2 = canonical(beta2.value()), out.parameters.beta3 = canonical(beta3.value());
  m.z_shift = canonical(m.z_shift);
  out.map = m;
  return out;
}

DhAngleText parse_dh_angle(const std::string& raw, bool degrees) {
  DhAngleText out;
  const std::string text = trim(raw);
  UpwardRounding up;
  static const std::regex pi_form(R"(([+-]?)(?:([0-9]+)\s*\*\s*)?pi(?:\s*/\s*([0-9]+))?)");
  std::smatch m;
  if (std::regex_match(text, m, pi_form)) {
    if (degrees) {
      out.error = "'" + text + "': pi is for angles = radians (here angles are in degrees)";
      return out;
    }
    const long k = m[2].matched ? std::stol(m[2].str()) : 1;
    const long den = m[3].matched ? std::stol(m[3].str()) : 1;
    if (den == 0 || k > 1000000 || den > 1000000) {
      out.error = "'" + text + "': bad multiple of pi";
      return out;
    }
    const long sign = m[1].str() == "-" ? -1 : 1;
    if ((2 * k) % den == 0) {
      out.angle = DhAngle::right_angles(static_cast<int>(sign * 2 * k / den));
    } else {
      out.angle.rest = Interval(static_cast<double>(sign * k)) * pi_interval() / Interval(static_cast<double>(den));
    }
    out.ok = true;
    return out;
  }
  Interval x;
  if (!text.empty() && text.front() == '[') {
    const std::vector<std::string> ends = [&] {
      std::vector<std::string> e;
      if (text.back() != ']') return e;
      const std::string inside = text.substr(1, text.size() - 2);
      const std::size_t comma = inside.find(',');
      if (comma == std::string::npos || inside.find(',', comma + 1) != std::string::npos) return e;
      e = {trim(inside.substr(0, comma)), trim(inside.substr(comma + 1))};
      return e;
    }();
    const auto a = ends.size() == 2 ? parse_decimal(ends[0]) : std::nullopt;
    const auto b = ends.size() == 2 ? parse_decimal(ends[1]) : std::nullopt;
    if (!a || !b) {
      out.error = "bad angle '" + text + "' (expected a decimal, an interval [lo, hi] or a multiple of pi)";
      return out;
    }
    if (lo(*a) > hi(*b)) {
      out.error = "reversed interval '" + text + "' (lo > hi)";
      return out;
    }
    x = Interval(lo(*a), hi(*b), true);
  } else {
    const auto v = parse_decimal(text);
    if (!v) {
      out.error = "bad angle '" + text + "' (expected a decimal, an interval [lo, hi]" +
                  std::string(degrees ? ")" : " or a multiple of pi such as pi/2)");
      return out;
    }
    x = *v;
  }
  if (degrees) {
    const double v = lo(x);
    if (v == hi(x) && std::abs(v) <= 1e6 && std::fmod(v, 90.0) == 0.0) {
      out.angle = DhAngle::right_angles(static_cast<int>(v / 90.0));
    } else {
      out.angle.rest = x * (pi_interval() / Interval(180.0));
    }
  } else {
    out.angle.rest = x;
  }
  out.ok = true;
  return out;
}

std::vector<std::string> split_dh_fields(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char ch : text) {
    if (ch == '[') ++depth;
    if (ch == ']') --depth;
    if (ch == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(trim(cur));
  return out;
}

namespace {

std::string number_text(const Interval& x) {
  char buf[96];
  if (lo(x) == hi(x)) std::snprintf(buf, sizeof buf, "%.17g", lo(x) == 0.0 ? 0.0 : lo(x));
  else std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", lo(x), hi(x));
  return buf;
}

std::string angle_text(const DhAngle& a) {
  char buf[160];
  if (a.exact()) {
    std::snprintf(buf, sizeof buf, "%.17g (%d right angles, exact)", a.approx() == 0.0 ? 0.0 : a.approx(),
                  a.quarter_turns);
  } else {
    UpwardRounding up;
    const Interval v = a.value();
    std::snprintf(buf, sizeof buf, "%.17g (in [%.17g, %.17g])", mid(v), lo(v), hi(v));
  }
  return buf;
}

}  // namespace

std::string describe(const DhJointMap& m) {
  return "theta2 = q2 + " + angle_text(m.offset2) + "\ntheta3 = " + (m.sign3 > 0 ? "" : "-") + "q3 + " +
         angle_text(m.offset3) + "\nz = " + (m.z_sign > 0 ? "h - " : "-(h - ") + number_text(m.z_shift) +
         (m.z_sign > 0 ? "" : ")");
}

}  // namespace thom
