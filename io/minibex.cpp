#include "io/minibex.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/result_file.hpp"
#include "model/kinematic_map.hpp"
#include "search/ball_domain.hpp"

namespace thom {
namespace {

using Expr = std::string;  // a Minibex identifier or literal; "0" and "1" are simplified

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);  // reads back as the same double
  return buf;
}

std::string interval_text(const Interval& x) {
  return lo(x) == hi(x) ? num(lo(x)) : "[" + num(lo(x)) + ", " + num(hi(x)) + "]";
}

// Straight-line code of one function body: every operation is a temporary `tN = ...;`.
class Code {
 public:
  Expr let(const std::string& expr) {
    const Expr name = "t" + std::to_string(lines_.size());
    lines_.push_back("  " + name + " = " + expr + ";\n");
    return name;
  }
  std::string body() const {
    std::string s;
    for (const auto& l : lines_) s += l;
    return s;
  }

 private:
  std::vector<std::string> lines_;
};

// Real values: Minibex expressions.
struct Scalar {
  using T = Expr;
  Code& code;
  T constant(const Expr& e) const { return e; }
  T add(const T& a, const T& b) const {
    if (a == "0") return b;
    if (b == "0") return a;
    return code.let(a + " + " + b);
  }
  T neg(const T& a) const { return a == "0" ? a : code.let("-" + a); }
  T sub(const T& a, const T& b) const {
    if (b == "0") return a;
    if (a == "0") return neg(b);
    return code.let(a + " - " + b);
  }
  T mul(const T& a, const T& b) const {
    if (a == "0" || b == "0") return "0";
    if (a == "1") return b;
    if (b == "1") return a;
    return code.let(a + "*" + b);
  }
};

// The pair x± = m ± √r·u by its symmetric and antisymmetric parts (src/DESIGN.md §Ball system):
// g(x±) = Σg ± √r·Δg, hence Σ(gh) = ΣgΣh + r·ΔgΔh and Δ(gh) = ΣgΔh + ΔgΣh, exactly.
struct Pair {
  struct T {
    Expr s, d;
  };
  Scalar sc;
  T constant(const Expr& e) const { return {e, "0"}; }
  T add(const T& a, const T& b) const { return {sc.add(a.s, b.s), sc.add(a.d, b.d)}; }
  T sub(const T& a, const T& b) const { return {sc.sub(a.s, b.s), sc.sub(a.d, b.d)}; }
  T neg(const T& a) const { return {sc.neg(a.s), sc.neg(a.d)}; }
  T mul(const T& a, const T& b) const {
    return {sc.add(sc.mul(a.s, b.s), sc.mul("r", sc.mul(a.d, b.d))),
            sc.add(sc.mul(a.s, b.d), sc.mul(a.d, b.s))};
  }
};

// Values with their partial derivatives in (θ2, θ3) up to `order` (0, 1 or 2), over a
// base algebra B (Leibniz rule).
template <class B>
struct Jet {
  using V = typename B::T;
  struct T {
    int order = 0;
    V v, d2, d3, d22, d23, d33;
  };
  B base;
  V zero() const { return base.constant("0"); }
  T constant(const Expr& e) const {
    const V z = zero();
    return {2, base.constant(e), z, z, z, z, z};
  }
  T add(const T& a, const T& b) const { return lift(a, b, [&](const V& x, const V& y) { return base.add(x, y); }); }
  T sub(const T& a, const T& b) const { return lift(a, b, [&](const V& x, const V& y) { return base.sub(x, y); }); }
  T neg(const T& a) const { return sub(constant("0"), a); }
  T mul(const T& a, const T& b) const {
    const B& m = base;
    T c;
    c.order = std::min(a.order, b.order);
    c.v = m.mul(a.v, b.v);
    c.d2 = c.d3 = c.d22 = c.d23 = c.d33 = zero();
    if (c.order >= 1) {
      c.d2 = m.add(m.mul(a.d2, b.v), m.mul(a.v, b.d2));
      c.d3 = m.add(m.mul(a.d3, b.v), m.mul(a.v, b.d3));
    }
    if (c.order >= 2) {
      auto second = [&](const V& aij, const V& ai, const V& aj, const V& bij, const V& bi, const V& bj) {
        return m.add(m.add(m.mul(aij, b.v), m.mul(a.v, bij)),
                     m.add(m.mul(ai, bj), m.mul(aj, bi)));
      };
      c.d22 = second(a.d22, a.d2, a.d2, b.d22, b.d2, b.d2);
      c.d23 = second(a.d23, a.d2, a.d3, b.d23, b.d2, b.d3);
      c.d33 = second(a.d33, a.d3, a.d3, b.d33, b.d3, b.d3);
    }
    return c;
  }
  /// cos θ or sin θ of joint `var` (0: θ2, 1: θ3), given the base values of both.
  T trig(int var, const V& value, const V& derivative, int order) const {
    const V z = zero();
    T t{order, value, z, z, z, z, z};
    const V second = base.neg(value);
    if (var == 0) t.d2 = derivative, t.d22 = second;
    else t.d3 = derivative, t.d33 = second;
    return t;
  }
  /// ∂/∂θ2 and ∂/∂θ3 of a jet, one order lower.
  static T d2_of(const T& a) { return {a.order - 1, a.d2, a.d22, a.d23, a.d22, a.d22, a.d22}; }
  static T d3_of(const T& a) { return {a.order - 1, a.d3, a.d23, a.d33, a.d33, a.d33, a.d33}; }

 private:
  template <class F>
  T lift(const T& a, const T& b, F f) const {
    T c;
    c.order = std::min(a.order, b.order);
    c.v = f(a.v, b.v);
    c.d2 = c.d3 = c.d22 = c.d23 = c.d33 = zero();
    if (c.order >= 1) c.d2 = f(a.d2, b.d2), c.d3 = f(a.d3, b.d3);
    if (c.order >= 2) c.d22 = f(a.d22, b.d22), c.d23 = f(a.d23, b.d23), c.d33 = f(a.d33, b.d33);
    return c;
  }
};

// The named constants of the model; a parameter that is exactly 0 is written as 0 so
// that the expressions simplify as thom's polynomials do.
struct Names {
  Expr d2, d3, d4, r2, r3, ca2, sa2, ca3, sa3;
};

Names names(const Parameters& p) {
  auto zero_or = [&](int i, const char* name, const char* if_zero = "0") -> Expr {
    return lo(p[i]) == 0.0 && hi(p[i]) == 0.0 ? if_zero : name;
  };
  return {zero_or(0, "d2"), zero_or(1, "d3"), zero_or(2, "d4"), zero_or(3, "r2"),
          zero_or(4, "r3"), zero_or(5, "ca2"), zero_or(5, "sa2", "1"), zero_or(6, "ca3"), "sa3"};
}

// The tip P(θ) of model/kinematic_map.cpp, in any algebra A with leaves c2, s2, c3, s3.
template <class A>
std::array<typename A::T, 3> tip(const A& a, const Names& n, const typename A::T& c2,
                                 const typename A::T& s2, const typename A::T& c3,
                                 const typename A::T& s3) {
  auto k = [&](const Expr& e) { return a.constant(e); };
  const auto px = a.add(a.mul(k(n.d4), c3), k(n.d3));
  const auto py = a.sub(a.mul(a.mul(k(n.d4), k(n.ca3)), s3), a.mul(k(n.r3), k(n.sa3)));
  const auto pz = a.sub(a.add(a.mul(a.mul(k(n.d4), k(n.sa3)), s3), a.mul(k(n.r3), k(n.ca3))), k(n.r2));
  const auto u = a.add(a.sub(a.mul(px, c2), a.mul(py, s2)), k(n.d2));
  const auto v = a.add(a.mul(px, s2), a.mul(py, c2));
  return {u, a.sub(a.mul(k(n.ca2), v), a.mul(k(n.sa2), pz)),
          a.add(a.mul(k(n.sa2), v), a.mul(k(n.ca2), pz))};
}

// σ (KinematicMap::sigma) from P, ∂P/∂θ2 and ∂P/∂θ3: det Df, or G = det Df / p_x when
// the determinant factors (p_y ≡ 0): G = −2 det[(−y, x, 0), RotX(α2)(−s2, c2, 0), ∂P/∂θ3].
template <class A>
typename A::T sigma(const A& a, const Names& n, bool factors,
                    const std::array<typename A::T, 3>& p, const std::array<typename A::T, 3>& p2,
                    const std::array<typename A::T, 3>& p3, const typename A::T& c2,
                    const typename A::T& s2) {
  const auto two = a.constant("2");
  if (!factors) {
    const auto f1_2 = a.mul(two, a.add(a.mul(p[0], p2[0]), a.mul(p[1], p2[1])));
    const auto f1_3 = a.mul(two, a.add(a.mul(p[0], p3[0]), a.mul(p[1], p3[1])));
    return a.sub(a.mul(f1_2, p3[2]), a.mul(f1_3, p2[2]));
  }
  const auto b0 = a.neg(s2);
  const auto b1 = a.mul(a.constant(n.ca2), c2);
  const auto b2 = a.mul(a.constant(n.sa2), c2);
  // det3 with first column (−y, x, 0): −y (b1 z3 − b2 y3) − x (b0 z3 − b2 x3)
  const auto m0 = a.sub(a.mul(b1, p3[2]), a.mul(b2, p3[1]));
  const auto m1 = a.sub(a.mul(b0, p3[2]), a.mul(b2, p3[0]));
  const auto det = a.sub(a.neg(a.mul(p[1], m0)), a.mul(p[0], m1));
  return a.mul(a.constant("-2"), det);
}

Parameters exported_parameters(const JobConfig& c) {
  Parameters p = c.manipulator;
  for (const SweepAxis& axis : c.sweep.axes) p[axis.parameter] = axis.range;  // the sweep's hull
  return p;
}

std::string header(const JobConfig& c, const char* what) {
  std::string s = "// " + std::string(what) + " of " + c.path + ", written by thom_mpi --export-minibex.\n";
  s += "// Solve with: ibexsolve FILE.mbx   (see io/minibex.hpp and src/DESIGN.md of thom).\n";
  if (c.sweep.active()) s += "// Swept parameters are given their whole sweep range.\n";
  return s;
}

std::string constants(const Parameters& p) {
  std::string s = "Constants\n";
  for (int i = 0; i < kParamCount; ++i)
    s += "  " + std::string(Parameters::kNames[i]) + " = " + interval_text(p[i]) + ";\n";
  // α2 = π/2 − β2, α3 = −π/2 + β3
  s += "  ca2 = sin(beta2);\n  sa2 = cos(beta2);\n  ca3 = sin(beta3);\n  sa3 = -cos(beta3);\n";
  return s;
}

// One scalar function per equation (each with the whole body: Minibex has no shared
// temporaries between functions), and the constraints.
std::string functions(const std::string& args, const std::string& body,
                      const std::vector<Expr>& outputs, const char* prefix) {
  std::string s, ctr = "Constraints\n";
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string name = prefix + std::to_string(i + 1);
    s += "\nfunction " + name + "(" + args + ")\n" + body + "  return " + outputs[i] + ";\nend\n";
    ctr += "  " + name + "(" + args + ") = 0;\n";
  }
  return s + "\n" + ctr + "end\n";
}

void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!(out.flush())) throw FileError(path + ": cannot write Minibex file");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw FileError(path + ": cannot write Minibex file (" + ec.message() + ")");
}

}  // namespace

std::string minibex_cusp_system(const JobConfig& c) {
  const Parameters p = exported_parameters(c);
  const Names n = names(p);
  Code code;
  Scalar sc{code};
  Jet<Scalar> jet{sc};
  const Expr c2 = code.let("cos(theta2)"), s2 = code.let("sin(theta2)");
  const Expr c3 = code.let("cos(theta3)"), s3 = code.let("sin(theta3)");
  const auto C2 = jet.trig(0, c2, sc.neg(s2), 2), S2 = jet.trig(0, s2, c2, 2);
  const auto C3 = jet.trig(1, c3, sc.neg(s3), 2), S3 = jet.trig(1, s3, c3, 2);
  const auto P = tip(jet, n, C2, S2, C3, S3);
  // σ and its gradient: σ as a first-order jet of first-order inputs.
  using J = Jet<Scalar>;
  std::array<J::T, 3> P1, P2, P3;
  for (int i = 0; i < 3; ++i) P1[i] = P[i], P1[i].order = 1, P2[i] = J::d2_of(P[i]), P3[i] = J::d3_of(P[i]);
  auto c2_1 = C2, s2_1 = S2;
  c2_1.order = s2_1.order = 1;
  const auto sig = sigma(jet, n, KinematicMap(p).det_factors(), P1, P2, P3, c2_1, s2_1);
  // f1 = x² + y², f2 = z; F = Df·w with w = (−σ_θ3, σ_θ2).
  const auto f1 = jet.add(jet.mul(P[0], P[0]), jet.mul(P[1], P[1]));
  const Expr w1 = sc.neg(sig.d3), w2 = sig.d2;
  const Expr F1 = sc.add(sc.mul(f1.d2, w1), sc.mul(f1.d3, w2));
  const Expr F2 = sc.add(sc.mul(P[2].d2, w1), sc.mul(P[2].d3, w2));

  std::string s = header(c, "Cusp system (paper eq. 2) Df.w = 0, w = (-dsigma/dtheta3, dsigma/dtheta2),");
  s += "// sigma = det Df, or det Df / (d3 + d4 cos theta3) when r3 = beta3 = 0. Roots with w = 0\n"
       "// or Df = 0 are not cusps (src/DESIGN.md of thom, Cusp system).\n";
  s += constants(p);
  s += "\nVariables\n  theta2 in " + interval_text(c.search.theta2) + ";\n  theta3 in " +
       interval_text(c.search.theta3) + ";\n";
  return s + functions("theta2, theta3", code.body(), {F1, F2}, "cusp");
}

std::string minibex_ball_system(const JobConfig& c) {
  const Parameters p = exported_parameters(c);
  const Names n = names(p);
  Code code;
  Scalar sc{code};
  Pair pair{sc};
  Jet<Pair> jet{pair};
  // Leaves: θ2± = m2 ± √r cos φ, θ3± = m3 ± √r sin φ; with t = r s², s = cos φ or sin φ,
  //   Σ cos θ = cos m · C(t), Δ cos θ = −sin m · s · S(t),
  //   Σ sin θ = sin m · C(t), Δ sin θ =  cos m · s · S(t),
  // C(t) = cos √t, S(t) = sin √t / √t (cosh, sinh for t < 0): on |t| ≤ 1 their Taylor
  // series to degree 10 plus `rest`, which bounds the remainder (< 2/22!).
  auto horner = [](const Expr& t, int first) {
    std::string e = "1";
    for (int k = 10; k >= 1; --k) e = "1 - " + t + "/" + std::to_string((2 * k + first - 1) * (2 * k + first)) + "*(" + e + ")";
    return e;
  };
  auto C = [&](const Expr& t) {
    return code.let("chi(" + t + " - 1, chi(-" + t + " - 1, " + horner(t, 0) + " + rest, cosh(sqrt(abs(" + t +
                    ")))), cos(sqrt(abs(" + t + "))))");
  };
  auto S = [&](const Expr& t) {
    const std::string q = "sqrt(abs(" + t + "))";
    return code.let("chi(" + t + " - 1, chi(-" + t + " - 1, " + horner(t, 1) + " + rest, sinh(" + q + ")/" + q +
                    "), sin(" + q + ")/" + q + ")");
  };
  auto leaves = [&](const char* m, const Expr& s) {
    const Expr cm = code.let(std::string("cos(") + m + ")"), sm = code.let(std::string("sin(") + m + ")");
    const Expr t = code.let("r*" + s + "*" + s);
    const Expr Ct = C(t), St = S(t);
    const Expr sS = sc.mul(s, St);
    return std::array<Pair::T, 2>{Pair::T{sc.mul(cm, Ct), sc.neg(sc.mul(sm, sS))},
                                  Pair::T{sc.mul(sm, Ct), sc.mul(cm, sS)}};
  };
  const auto L2 = leaves("m2", code.let("cos(phi)"));
  const auto L3 = leaves("m3", code.let("sin(phi)"));
  const auto C2 = jet.trig(0, L2[0], pair.neg(L2[1]), 1), S2 = jet.trig(0, L2[1], L2[0], 1);
  const auto C3 = jet.trig(1, L3[0], pair.neg(L3[1]), 1), S3 = jet.trig(1, L3[1], L3[0], 1);
  const auto P = tip(jet, n, C2, S2, C3, S3);
  std::array<Pair::T, 3> P0, P2, P3;
  for (int i = 0; i < 3; ++i) P0[i] = P[i].v, P2[i] = P[i].d2, P3[i] = P[i].d3;
  const auto sig = sigma(pair, n, KinematicMap(p).det_factors(), P0, P2, P3, L2[0], L2[1]);
  const auto f1 = pair.add(pair.mul(P0[0], P0[0]), pair.mul(P0[1], P0[1]));

  std::string s = header(c, "Ball system (Delta f1, Delta f2, Sigma sigma, Delta sigma) = 0");
  s += "// in (m2, m3, r, phi): the pair x+- = m +- sqrt(r) (cos phi, sin phi). Roots with r > 0 are\n"
       "// nodes (keep those with both points in the joint box J), r = 0 cusps, r < 0 no real pair.\n"
       "// Roots on the seams (phi = 0 ~ pi, m +- 2 pi) are the same node found twice\n"
       "// (src/DESIGN.md of thom, Ball system).\n";
  s += "// J = " + interval_text(c.search.theta2) + " x " + interval_text(c.search.theta3) + "\n";
  s += constants(p) + "  rest = [-1e-20, 1e-20];\n";
  const Box<4> d = BallDomain::box();
  s += "\nVariables\n  m2 in " + interval_text(d(kM2)) + ";\n  m3 in " + interval_text(d(kM3)) + ";\n  r in " +
       interval_text(d(kR)) + ";\n  phi in " + interval_text(d(kPhi)) + ";\n";
  return s + functions("m2, m3, r, phi", code.body(), {f1.d, P0[2].d, sig.s, sig.d}, "ball");
}

std::vector<std::string> export_minibex(const JobConfig& c, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir + ": cannot create folder (" + ec.message() + ")");
  const std::string stem = (std::filesystem::path(dir) / std::filesystem::path(c.path).stem()).string();
  const std::vector<std::string> paths = {stem + "_cusp.mbx", stem + "_ball.mbx"};
  write_file(paths[0], minibex_cusp_system(c));
  write_file(paths[1], minibex_ball_system(c));
  return paths;
}

}  // namespace thom
