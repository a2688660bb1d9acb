// The certified pair tests (src/collision/pair_test) on random capsules of random bodies of
// random manipulators (twists β2, β3 and offset r3 not zero, some parameters intervals),
// over random joint boxes, both methods: every "free" verdict is free and every
// "colliding" verdict collides at sample points of the box, by the independent geometry
// of collision_oracle. Also the frames: thom's chain at a point against the oracle's.
#include <gtest/gtest.h>

#include <random>

#include "collision/chain_motion.hpp"
#include "collision/pair_test.hpp"
#include "collision_oracle.hpp"

namespace collision_test {
namespace {

using collision_oracle::L;
using thom::Interval;

struct World {
  thom::Parameters params;
  thom::CollisionSpec spec;
};

World random_world(std::mt19937_64& rng, bool interval_parameters) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 2.0);
  World w;
  auto param = [&](double v) {
    return interval_parameters && u(rng) > 0.3 ? Interval(v, v + 1e-3 * std::abs(u(rng)), true) : Interval(v);
  };
  w.params.d2 = param(pos(rng)), w.params.d3 = param(pos(rng)), w.params.d4 = param(pos(rng));
  w.params.r2 = param(u(rng)), w.params.r3 = param(0.5 * u(rng));
  w.params.beta2 = param(0.3 * u(rng)), w.params.beta3 = param(0.3 * u(rng));
  for (int i = 0; i < 6; ++i) {
    thom::CapsuleSpec c;
    c.name = "s" + std::to_string(i);
    c.body = static_cast<thom::Body>(i % 4);
    c.obstacle = i >= 4;
    if (c.obstacle) c.body = thom::Body::Base;
    for (int k = 0; k < 3; ++k) c.a[k] = Interval(1.5 * u(rng)), c.b[k] = Interval(1.5 * u(rng));
    c.radius = Interval(0.05 + 0.3 * std::abs(u(rng)));
    w.spec.solids.push_back(c);
  }
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) w.spec.pairs.push_back({i, j});
  return w;
}

L worst_case_gap(const World& w, const std::vector<collision_oracle::Capsule>& caps, int pair, L t1, L t2, L t3,
                 std::mt19937_64& rng) {
  // The parameters and capsules are intervals: sample their corners too.
  collision_oracle::Arm arm = collision_oracle::arm_of(w.params);
  std::uniform_int_distribution<int> coin(0, 1);
  auto pick = [&](const Interval& x) { return static_cast<L>(coin(rng) ? lo(x) : hi(x)); };
  arm.d2 = pick(w.params.d2), arm.d3 = pick(w.params.d3), arm.d4 = pick(w.params.d4);
  arm.r2 = pick(w.params.r2), arm.r3 = pick(w.params.r3), arm.beta2 = pick(w.params.beta2), arm.beta3 = pick(w.params.beta3);
  return collision_oracle::gap(arm, caps[w.spec.pairs[pair][0]], caps[w.spec.pairs[pair][1]], t1, t2, t3);
}

void run(thom::PairMethod method, int worlds, bool interval_parameters) {
  std::mt19937_64 rng(method == thom::PairMethod::Plane ? 17 : 23);
  int free = 0, colliding = 0, bad = 0;
  for (int n = 0; n < worlds; ++n) {
    World w = random_world(rng, interval_parameters);
    w.spec.method = method;
    thom::UpwardRounding up;
    const thom::PairTester tester(w.spec, w.params);
    thom::PairTester::OnBox on_box(tester);
    const auto caps = collision_oracle::capsules(w.spec);
    std::uniform_real_distribution<double> angle(-3.2, 3.2), logw(-9.0, -0.5);
    for (int b = 0; b < 40; ++b) {
      thom::Box<3> x;
      for (int k = 0; k < 3; ++k) {
        const double c = angle(rng), r = 0.5 * std::exp(logw(rng));
        x(k) = Interval(c - r, c + r, true);
      }
      on_box.reset(x);
      for (int p = 0; p < tester.pair_count(); ++p) {
        const thom::PairVerdict v = on_box.test(p);
        if (v == thom::PairVerdict::Unknown) continue;
        (v == thom::PairVerdict::Free ? free : colliding)++;
        for (int s = 0; s < 10; ++s) {
          std::uniform_real_distribution<double> u0(lo(x(0)), hi(x(0))), u1(lo(x(1)), hi(x(1))), u2(lo(x(2)), hi(x(2)));
          const L g = worst_case_gap(w, caps, p, u0(rng), u1(rng), u2(rng), rng);
          if (v == thom::PairVerdict::Free && g <= -1e-12L) ++bad;
          if (v == thom::PairVerdict::Colliding && g > 1e-12L) ++bad;
        }
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(free, 500);
  EXPECT_GT(colliding, 100);
  std::printf("  %d free and %d colliding verdicts sampled\n", free, colliding);
}

TEST(CollisionPairTests, PlaneAndWitnessAreSound) { run(thom::PairMethod::Plane, 100, false); }
TEST(CollisionPairTests, PlaneAndWitnessAreSoundForParameterBoxes) { run(thom::PairMethod::Plane, 60, true); }
TEST(CollisionPairTests, PaperSubSegmentsAreSound) { run(thom::PairMethod::SubSegments, 30, true); }

// thom's affine body maps at a point enclose the oracle's chain (in the link1 frame:
// the world turned back by θ1).
TEST(CollisionPairTests, FramesAgreeWithTheChain) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 200; ++n) {
    World w = random_world(rng, false);
    thom::UpwardRounding up;
    const thom::ChainMotion chain(w.params);
    const double t1 = u(rng), t2 = u(rng), t3 = u(rng);
    const auto maps = chain.at(t1, t2, t3);
    const collision_oracle::Arm arm = collision_oracle::arm_of(w.params);
    for (int body = 0; body < 4; ++body) {
      const collision_oracle::V q = {u(rng), u(rng), u(rng)};
      const thom::Vec3I p = maps[body].apply({Interval(double(q[0])), Interval(double(q[1])), Interval(double(q[2]))});
      // Back to the world: RotZ(θ1).
      const collision_oracle::V o = collision_oracle::world(arm, body, q, t1, t2, t3);
      const L c = cosl(t1), s = sinl(t1);
      const L x = c * mid(p[0]) - s * mid(p[1]), y = s * mid(p[0]) + c * mid(p[1]);
      EXPECT_NEAR(double(x), double(o[0]), 1e-12);
      EXPECT_NEAR(double(y), double(o[1]), 1e-12);
      EXPECT_NEAR(double(mid(p[2])), double(o[2]), 1e-12);
      for (int k = 0; k < 3; ++k) EXPECT_LT(width(p[k]), 1e-12);
    }
  }
}

}  // namespace
}  // namespace collision_test
