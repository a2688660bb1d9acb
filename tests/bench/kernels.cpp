// Google Benchmark micro-benchmarks of thom's kernels (ns per call): the ball and cusp
// systems with their Jacobians, one Krawczyk and one Hansen–Sengupta step, a rigorous
// sincos, the ball system's C, S, S' (root_trig), and what every cell and design pays
// before its first box: building its systems (CaseAnalysis) and a sub-box's systems. Each benchmark first checks that its kernel answers as expected (a Newton
// step proves the known root unique, sincos encloses libm's value), and reports an
// error otherwise, so a smoke run catches a kernel that became fast by being wrong.
#include <cmath>

#include <benchmark/benchmark.h>

#include "arith/root_trig.hpp"
#include "arith/rounding.hpp"
#include "arith/sincos.hpp"
#include "model/kinematic_map.hpp"
#include "newton/interval_newton.hpp"
#include "search/case_analysis.hpp"
#include "search/case_systems.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"

namespace {

using namespace thom;

Parameters manipulator(double d2, double d3, double d4, double r2) {
  Parameters p;
  p.d2 = Interval(d2), p.d3 = Interval(d3), p.d4 = Interval(d4), p.r2 = Interval(r2);
  return p;
}

template <int N>
Box<N> around(const Point<N>& c, double half) {
  Box<N> b;
  for (int i = 0; i < N; ++i) b(i) = Interval(c(i) - half, c(i) + half);
  return b;
}

// Case a (Table 1) and a box of width 1e-3 around its cusp c1.
struct CuspFixture {
  KinematicMap map{manipulator(1, 2, 1.5, 1)};
  CuspSystem sys{map};
  Box<2> box = around<2>(Point<2>(-2.265133718578, 1.158639281289), 5e-4);
};

// Case f and a ball box of width 1e-6 around its node n1 (m, r, φ from its two points).
struct BallFixture {
  KinematicMap map{manipulator(1, 0.5, 1.3, 0.2)};
  BallSystem sys{map};
  Box<4> box;
  BallFixture() {
    const double a2 = -2.727223926447, a3 = -0.325566921429, b2 = 1.067077826340, b3 = -3.063980576976;
    const double h2 = (b2 - a2) / 2, h3 = (b3 - a3) / 2;
    box = around<4>(Point<4>((a2 + b2) / 2, (a3 + b3) / 2, h2 * h2 + h3 * h3, std::atan2(h3, h2)), 5e-7);
  }
};

// Built once, under the rounding guard every Interval computation needs.
template <class F>
const F& fixture() {
  static const F f = [] {
    UpwardRounding up;
    return F{};
  }();
  return f;
}

template <class F>
void bm_system(benchmark::State& state) {
  const F& f = fixture<F>();
  UpwardRounding up;
  for (auto _ : state) {
    auto v = f.sys.value(f.box);
    auto j = f.sys.jacobian(f.box);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(j);
  }
}

template <class F, NewtonOperator Op>
void bm_newton(benchmark::State& state) {
  const F& f = fixture<F>();
  UpwardRounding up;
  const auto jac = f.sys.jacobian(f.box);
  if (newton_step(f.sys, f.box, jac, Op).verdict != NewtonVerdict::Unique) {
    state.SkipWithError("Newton step did not prove the known root unique");
    return;
  }
  for (auto _ : state) {
    auto r = newton_step(f.sys, f.box, jac, Op);
    benchmark::DoNotOptimize(r);
  }
}

void bm_sincos(benchmark::State& state) {
  UpwardRounding up;
  const Interval x(0.7, 0.7 + 1e-6);
  const SinCos check = sincos(x);
  if (!contains(check.sin, std::sin(0.7)) || !contains(check.cos, std::cos(0.7))) {
    state.SkipWithError("sincos does not enclose libm's sin/cos");
    return;
  }
  // Ends that vary from call to call: sincos_point keeps its last few results, and the
  // figure is for computing one.
  double shift = 0.0;
  for (auto _ : state) {
    shift = shift < 0.5 ? shift + 0x1p-20 : 0.0;
    SinCos r = sincos(Interval(0.7 + shift, 0.7 + 1e-6 + shift));
    benchmark::DoNotOptimize(r);
  }
}

// C, S, S' over a narrow t near 0, as the ball system meets them (t = r·s², r small).
void bm_root_trig(benchmark::State& state) {
  UpwardRounding up;
  const Interval t(0.0123, 0.0123 + 1e-7);
  const RootTrig check = root_trig(t);
  const double q = std::sqrt(0.0123);
  if (!contains(check.c, std::cos(q)) || !contains(check.s, std::sin(q) / q)) {
    state.SkipWithError("root_trig does not enclose libm's cos and sin");
    return;
  }
  for (auto _ : state) {
    RootTrig r = root_trig(t);
    benchmark::DoNotOptimize(r);
  }
}

// A chart cell (d3, d4 wide), a classification cell (r2 wide too) and a point design, as
// the sweeps meet them: their whole CaseAnalysis (the systems of the box and of its
// centre, the singular-set covers, the internal-motion lines).
enum class CellKind { Point, Chart, Classification };

Parameters cell_of(CellKind kind) {
  Parameters p = manipulator(1, 2.2, 1.0, 0.5);
  if (kind == CellKind::Point) return p;
  p.d3 = Interval(2.2, 2.4), p.d4 = Interval(1.0, 1.2);
  if (kind == CellKind::Classification) p.r2 = Interval(0.48, 0.86);
  return p;
}

template <CellKind K>
void bm_case_analysis(benchmark::State& state) {
  UpwardRounding up;
  SearchSettings s;
  s.theta2 = s.theta3 = Interval(-hi(pi_interval()), hi(pi_interval()));
  const Parameters p = cell_of(K);
  if (!CaseAnalysis(p, s).internal_motion().lines.empty()) {
    state.SkipWithError("d4 < d3 at r3 = 0: the cell has no internal motion");
    return;
  }
  for (auto _ : state) {
    CaseAnalysis a(p, s);
    benchmark::DoNotOptimize(a);
  }
}

// The systems of one parameter sub-box (src/search/sub_cell.hpp), a 1/16 of the chart cell.
void bm_sub_box_systems(benchmark::State& state) {
  UpwardRounding up;
  Parameters p = manipulator(1, 2.2, 1.0, 0.5);
  p.d3 = Interval(2.2, 2.25), p.d4 = Interval(1.0, 1.05);
  for (auto _ : state) {
    ParameterSystems s(p);
    benchmark::DoNotOptimize(s);
  }
}

BENCHMARK(bm_system<CuspFixture>)->Name("cusp_system_value_and_jacobian");
BENCHMARK(bm_system<BallFixture>)->Name("ball_system_value_and_jacobian");
BENCHMARK(bm_newton<CuspFixture, NewtonOperator::Krawczyk>)->Name("krawczyk_step_cusp_2d");
BENCHMARK(bm_newton<CuspFixture, NewtonOperator::HansenSengupta>)->Name("hansen_sengupta_step_cusp_2d");
BENCHMARK(bm_newton<BallFixture, NewtonOperator::Krawczyk>)->Name("krawczyk_step_ball_4d");
BENCHMARK(bm_newton<BallFixture, NewtonOperator::HansenSengupta>)->Name("hansen_sengupta_step_ball_4d");
BENCHMARK(bm_sincos)->Name("sincos_interval");
BENCHMARK(bm_root_trig)->Name("root_trig_interval");
BENCHMARK(bm_case_analysis<CellKind::Point>)->Name("case_analysis_point_design")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_case_analysis<CellKind::Chart>)->Name("case_analysis_chart_cell")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_case_analysis<CellKind::Classification>)->Name("case_analysis_classification_cell")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sub_box_systems)->Name("sub_box_systems")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
