// thom's own values of the cusp and ball systems at random points, for the Minibex
// export test (test_minibex.py evaluates the exported expressions at the same points).
//   minibex_values CONFIG COUNT SEED
// prints lines "cusp θ2 θ3 lo hi lo hi" and "ball m2 m3 r φ lo hi lo hi lo hi lo hi".
#include <cstdio>
#include <random>
#include <string>

#include "io/job_config.hpp"
#include "model/kinematic_map.hpp"
#include "search/ball_domain.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: minibex_values CONFIG COUNT SEED\n");
    return 2;
  }
  const thom::JobConfig config = thom::load_config(argv[1]);
  const int count = std::stoi(argv[2]);
  std::mt19937_64 rng(std::stoull(argv[3]));
  auto uniform = [&](const thom::Interval& x) {
    return std::uniform_real_distribution<double>(thom::lo(x), thom::hi(x))(rng);
  };
  const thom::KinematicMap map(config.manipulator);
  const thom::CuspSystem cusp(map);
  const thom::BallSystem ball(map);
  for (int i = 0; i < count; ++i) {
    const double t2 = uniform(config.search.theta2), t3 = uniform(config.search.theta3);
    const auto v = cusp.value(thom::Box<2>(thom::Interval(t2), thom::Interval(t3)));
    std::printf("cusp %.17g %.17g", t2, t3);
    for (int k = 0; k < 2; ++k) std::printf(" %.17g %.17g", thom::lo(v(k)), thom::hi(v(k)));
    std::printf("\n");
  }
  const thom::Box<4> d = thom::BallDomain::box();
  for (int i = 0; i < count; ++i) {
    double x[4];
    for (int k = 0; k < 4; ++k) x[k] = uniform(d(k));
    if (i % 5 == 0) x[thom::kR] = 0.0;  // the cusps' r, where Δ is a derivative
    // Outside the domain too, to reach the closed forms of C and S (|r s²| > 1).
    if (i % 5 == 1) x[thom::kR] = std::uniform_real_distribution<double>(-4.0, 6.0)(rng);
    thom::Box<4> b;
    for (int k = 0; k < 4; ++k) b(k) = thom::Interval(x[k]);
    const auto v = ball.value(b);
    std::printf("ball %.17g %.17g %.17g %.17g", x[0], x[1], x[2], x[3]);
    for (int k = 0; k < 4; ++k) std::printf(" %.17g %.17g", thom::lo(v(k)), thom::hi(v(k)));
    std::printf("\n");
  }
  return 0;
}
