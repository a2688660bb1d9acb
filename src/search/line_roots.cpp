#include "search/line_roots.hpp"

#include "arith/constants.hpp"
#include "search/joint_domain.hpp"
#include "systems/ball_system.hpp"

namespace thom {
namespace {

// A zero of g in x for every value of the other inputs (parameters, and whatever g holds
// fixed), by the 1-D interval Newton operator N(X) = c − g(c)/g'(X): N(X) ⊂ int X proves
// existence and uniqueness in X; every zero of X stays in X ∩ N(X), so contracting first
// is sound. Returns a tight enclosure of the zero.
template <class G, class D>
std::optional<Interval> zero_in(const Interval& x, G g, D dg) {
  Interval cur = x;
  bool proved = false;
  for (int it = 0; it < 60; ++it) {
    const Interval d = dg(cur);
    if (contains_zero(d)) return std::nullopt;
    const double c = mid(cur);
    const Interval n = Interval(c) - g(c) / d;
    if (!proved && strict_subset(n, cur)) proved = true;
    Interval next;
    if (!intersect(n, cur, next)) return std::nullopt;  // no zero at all
    const bool shrinks = width(next) < 0.9 * width(cur);
    cur = next;
    if (proved && !shrinks) break;
    if (!proved && !shrinks) return std::nullopt;
  }
  if (!proved) return std::nullopt;
  return cur;
}

template <class System>
CuspSystem::Reading at(const System& sys, const Interval& t2, const Interval& t3) {
  return sys.read(Box<2>(t2, t3));
}
template <class System>
CuspSystem::LineReading lines_at(const System& sys, const Interval& t2, const Interval& t3) {
  return sys.read_lines(Box<2>(t2, t3));
}

}  // namespace

template <class System>
bool off_lines(const System& sys, const Interval& theta3) {
  if (!sys.det_factors()) return true;
  return !contains_zero(lines_at(sys, Interval(0.0), theta3).px);
}

template <class System>
bool may_share_a_line(const System& sys, const Box<2>& a, const Box<2>& b) {
  return !off_lines(sys, a(1)) && !off_lines(sys, b(1)) && locate_mod_2pi(a(1), b(1)) != Where::Outside;
}

template <class System>
std::optional<Interval> line_in(const System& sys, const Interval& theta3) {
  if (!sys.det_factors()) return std::nullopt;
  UpwardRounding up;
  return zero_in(
      theta3, [&](double c) { return lines_at(sys, Interval(0.0), Interval(c)).px; },
      [&](const Interval& t) { return lines_at(sys, Interval(0.0), t).dpx; });
}

template <class System>
bool cusp_root_on_line(const System& sys, const Box<2>& unique) {
  const std::optional<Interval> line = line_in(sys, unique(1));
  if (!line) return false;
  UpwardRounding up;
  // On the line H = (∂f/∂θ3)·∂σ/∂θ2: a zero of ∂σ/∂θ2 = w2 along it is a root of H.
  return zero_in(
             unique(0), [&](double c) { return at(sys, Interval(c), *line).w(1); },
             [&](const Interval& t) { return lines_at(sys, t, *line).dw2; })
      .has_value();
}

template <class System>
std::optional<LinePair> pair_on_line(const System& sys, const Box<2>& a, const Box<2>& b) {
  Interval common;
  if (!intersect(a(1), b(1), common)) return std::nullopt;
  const std::optional<Interval> line = line_in(sys, common);
  if (!line) return std::nullopt;
  UpwardRounding up;
  auto sigma_zero = [&](const Interval& t2) {
    return zero_in(
        t2, [&](double c) { return at(sys, Interval(c), *line).sigma; },
        [&](const Interval& t) { return at(sys, t, *line).w(1); });  // w2 = ∂σ/∂θ2
  };
  const std::optional<Interval> za = sigma_zero(a(0)), zb = sigma_zero(b(0));
  if (!za || !zb) return std::nullopt;
  return LinePair{*line, *za, *zb};
}

template <class System>
bool pair_root_on_line(const System& sys, const Box<4>& unique) {
  // The pair found lies in `unique` and solves system (3): it is the unique root.
  return pair_on_line(sys, Box<2>(unique(0), unique(1)), Box<2>(unique(2), unique(3))).has_value();
}

template <class System>
bool ball_root_on_line(const System& sys, const Box<4>& unique) {
  Box<2> plus, minus;
  if (!pair_points(unique, plus, minus)) return false;
  const std::optional<LinePair> p = pair_on_line(sys, plus, minus);
  if (!p) return false;
  UpwardRounding up;
  // Its ball coordinates: x± = (a2 or b2, line), x+ − x− = (a2 − b2, 0) = 2√r (cos φ, sin φ),
  // so φ = 0 (a2 > b2) or π (a2 < b2) and r = ((a2 − b2)/2)². It solves the ball system
  // (r > 0: one image, σ = 0 at both points); inside `unique` it is the unique root.
  const Interval half = (p->a2 - p->b2) * Interval(0.5);
  const Interval m2 = (p->a2 + p->b2) * Interval(0.5);
  const Interval r = sqr(half);
  const Interval phi = certainly_positive(half) ? Interval(0.0) : certainly_negative(half) ? pi_interval() : Interval(-1.0);
  if (lo(phi) < 0.0) return false;
  return subset(m2, unique(kM2)) && subset(p->line, unique(kM3)) && subset(r, unique(kR)) &&
         subset(phi, unique(kPhi));
}

template <class System>
bool sigma_off_lines(const System& sys, const Box<2>& x) {
  if (!sys.det_factors()) return true;
  UpwardRounding up;
  // Every zero of p_x in x(1) stays in x(1) ∩ N(x(1)): contract (no existence needed).
  Interval t = x(1);
  for (int it = 0; it < 8; ++it) {
    const Interval d = lines_at(sys, Interval(0.0), t).dpx;
    if (contains_zero(d)) break;
    const double c = mid(t);
    Interval next;
    if (!intersect(Interval(c) - lines_at(sys, Interval(0.0), Interval(c)).px / d, t, next)) return true;  // no line
    const bool shrinks = width(next) < 0.9 * width(t);
    t = next;
    if (!shrinks) break;
  }
  if (!contains_zero(lines_at(sys, Interval(0.0), t).px)) return true;
  return !contains_zero(at(sys, x(0), t).sigma);
}

template <class System>
bool line_pairs_stay(const System& sys, const Box<2>& a, const Box<2>& b) {
  if (!may_share_a_line(sys, a, b)) return true;
  return !contains_zero(sys.read(a).w(1)) && !contains_zero(sys.read(b).w(1)) &&
         !contains_zero(sys.read_lines(a).dpx) && !contains_zero(sys.read_lines(b).dpx);
}

#define THOM_LINE_ROOTS(System)                                                                   \
  template bool off_lines(const System&, const Interval&);                                        \
  template bool may_share_a_line(const System&, const Box<2>&, const Box<2>&);                    \
  template std::optional<Interval> line_in(const System&, const Interval&);                       \
  template bool sigma_off_lines(const System&, const Box<2>&);                                    \
  template bool cusp_root_on_line(const System&, const Box<2>&);                                  \
  template std::optional<LinePair> pair_on_line(const System&, const Box<2>&, const Box<2>&);     \
  template bool pair_root_on_line(const System&, const Box<4>&);                                  \
  template bool ball_root_on_line(const System&, const Box<4>&);                                  \
  template bool line_pairs_stay(const System&, const Box<2>&, const Box<2>&);
THOM_LINE_ROOTS(CuspSystem)
THOM_LINE_ROOTS(CuspSystem::OnSubBox)
#undef THOM_LINE_ROOTS

}  // namespace thom
