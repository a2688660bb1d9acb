// The collision analysis of the job cases against the independent geometry of
// collision_oracle (long double chain, closed-form segment distance) and the reference
// determinant (tests/reference): 10⁵ random joint points per paving — none in a free box
// collides, none in a colliding box is free, every free box's det sign holds —, the
// accessibility verdicts of every cusp and node point, the path verdicts, and the
// posture-change certificate re-checked from scratch.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "case_runs.hpp"
#include "collision_oracle.hpp"
#include "point_reading.hpp"

namespace collision_test {
namespace {

using collision_oracle::L;
using thom::Access;
using thom::Box;
using thom::PavingBox;

constexpr L kMargin = 1e-12L;  // the oracle's own rounding, and decimals as intervals
constexpr double kDetMargin = 1e-9;
const std::string kCases = THOM_CASES;

struct Geometry {
  collision_oracle::Arm arm;
  std::vector<collision_oracle::Capsule> caps;
  std::vector<std::array<int, 2>> pairs;
  reference::DesignValues<double> design;

  explicit Geometry(const CaseRun& r)
      : arm(collision_oracle::arm_of(r.config.manipulator)), caps(collision_oracle::capsules(r.spec())),
        pairs(r.spec().pairs) {
    design = {static_cast<double>(arm.d2), static_cast<double>(arm.d3), static_cast<double>(arm.d4),
              static_cast<double>(arm.r2), static_cast<double>(arm.r3), static_cast<double>(arm.beta2),
              static_cast<double>(arm.beta3)};
  }
  L gap(int p, L t1, L t2, L t3) const { return collision_oracle::gap(arm, caps[pairs[p][0]], caps[pairs[p][1]], t1, t2, t3); }
  L min_gap(L t1, L t2, L t3) const {
    L g = 1e300L;
    for (std::size_t p = 0; p < pairs.size(); ++p) g = std::min(g, gap(static_cast<int>(p), t1, t2, t3));
    return g;
  }
  double det(double t2, double t3) const { return reference::evaluate(design, t2, t3, 1).det; }
};

bool in_mask(const PavingBox& b, int p) { return (b.pairs[p / 64] >> (p % 64)) & 1u; }

// All paving boxes on a grid of cells over the domain (the test's own lookup).
struct Lookup {
  std::vector<const PavingBox*> boxes;
  Box<3> domain;
  int first, n;
  std::vector<std::vector<int>> cells;
  Lookup(const thom::CollisionReport& r, const Box<3>& dom, int dimension)
      : domain(dom), first(dimension == 3 ? 0 : 1), n(dimension == 3 ? 40 : 200) {
    for (const auto* list : {&r.free, &r.colliding, &r.undecided})
      for (const PavingBox& b : *list) boxes.push_back(&b);
    cells.resize(static_cast<std::size_t>(std::pow(n, 3 - first)));
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      std::array<int, 3> a{}, z{};
      for (int k = first; k < 3; ++k) a[k] = cell(k, lo(boxes[i]->box(k))), z[k] = cell(k, hi(boxes[i]->box(k)));
      for (int x = a[0]; x <= z[0]; ++x)
        for (int y = a[1]; y <= z[1]; ++y)
          for (int w = a[2]; w <= z[2]; ++w) cells[index(x, y, w)].push_back(static_cast<int>(i));
    }
  }
  int cell(int k, double v) const {
    const double l = lo(domain(k)), h = hi(domain(k));
    return std::clamp(static_cast<int>((v - l) / (h - l) * n), 0, n - 1);
  }
  std::size_t index(int x, int y, int w) const {
    return first == 0 ? (static_cast<std::size_t>(x) * n + y) * n + w : static_cast<std::size_t>(y) * n + w;
  }
  std::vector<const PavingBox*> at(const std::array<double, 3>& p) const {
    std::vector<const PavingBox*> out;
    for (const int i : cells[index(cell(0, p[0]), cell(1, p[1]), cell(2, p[2]))]) {
      bool in = true;
      for (int k = first; k < 3; ++k) in = in && lo(boxes[i]->box(k)) <= p[k] && p[k] <= hi(boxes[i]->box(k));
      if (in) out.push_back(boxes[i]);
    }
    return out;
  }
};

struct Tally {
  int free = 0, colliding = 0, undecided = 0, uncovered = 0, bad_free = 0, bad_colliding = 0, det_checked = 0,
      bad_det = 0;
};

Tally sample_paving(const CaseRun& r, const Geometry& g, int samples, unsigned seed) {
  const thom::CollisionAnalysis& a = *r.analysis->collision();
  const Lookup look(r.collision, a.domain(), a.dimension());
  std::mt19937_64 rng(seed);
  auto uniform = [&](const thom::Interval& x) { return std::uniform_real_distribution<double>(lo(x), hi(x))(rng); };
  Tally t;
  for (int s = 0; s < samples; ++s) {
    const double t1 = a.uses_theta1() ? uniform(a.domain()(0)) : uniform(thom::Interval(-3.14159, 3.14159));
    const std::array<double, 3> p = {a.uses_theta1() ? t1 : 0.0, uniform(a.domain()(1)), uniform(a.domain()(2))};
    const auto hits = look.at(p);
    if (hits.empty()) ++t.uncovered;
    for (const PavingBox* b : hits) {
      if (b->kind == thom::PavingClass::Free) {
        ++t.free;
        if (g.min_gap(t1, p[1], p[2]) <= -kMargin) ++t.bad_free;
        if (b->det_sign != 0) {
          const double d = g.det(p[1], p[2]);
          if (std::abs(d) > kDetMargin) {
            ++t.det_checked;
            if ((d > 0) != (b->det_sign > 0)) ++t.bad_det;
          }
        }
      } else if (b->kind == thom::PavingClass::Colliding) {
        ++t.colliding;
        L best = 1e300L;
        for (std::size_t q = 0; q < g.pairs.size(); ++q)
          if (in_mask(*b, static_cast<int>(q))) best = std::min(best, g.gap(static_cast<int>(q), t1, p[1], p[2]));
        if (best > kMargin) ++t.bad_colliding;
      } else {
        ++t.undecided;
      }
    }
  }
  return t;
}

void check_paving(const CaseRun& r, const Geometry& g) {
  const Tally t = sample_paving(r, g, 100000, 20240611u);
  EXPECT_EQ(t.uncovered, 0);
  EXPECT_EQ(t.bad_free, 0) << "sample points of free boxes that collide";
  EXPECT_EQ(t.bad_colliding, 0) << "sample points of colliding boxes that are free";
  EXPECT_EQ(t.bad_det, 0) << "free boxes whose det sign is wrong at a sample";
  EXPECT_GT(t.free, 1000);
  EXPECT_GT(t.det_checked, 1000);
  std::printf("  %d free, %d colliding, %d undecided samples; %d det signs checked\n", t.free, t.colliding,
              t.undecided, t.det_checked);
}

// A joint point's verdict against the oracle: 200 samples of its box (and of θ1).
void check_access(const CaseRun& r, const Geometry& g, const thom::Accessibility& acc, const Box<2>& joint,
                  const std::string& what) {
  const thom::CollisionAnalysis& a = *r.analysis->collision();
  std::mt19937_64 rng(7);
  auto uniform = [&](double l, double h) { return std::uniform_real_distribution<double>(l, h)(rng); };
  for (int s = 0; s < 200; ++s) {
    const double t2 = uniform(lo(joint(0)), hi(joint(0))), t3 = uniform(lo(joint(1)), hi(joint(1)));
    if (acc.verdict == Access::Free || acc.verdict == Access::PartlyFree) {
      const std::vector<thom::Interval> ranges =
          a.uses_theta1() ? acc.free_theta1 : std::vector<thom::Interval>{thom::Interval(-3.14159, 3.14159)};
      for (const thom::Interval& range : ranges) {
        const double t1 = uniform(lo(range), hi(range));
        EXPECT_GT(g.min_gap(t1, t2, t3), -kMargin) << what << " said collision-free at theta1 = " << t1;
      }
    } else if (acc.verdict == Access::Colliding) {
      const thom::Interval range = a.uses_theta1() ? a.spec().theta1 : thom::Interval(-3.14159, 3.14159);
      const double t1 = uniform(lo(range), hi(range));
      EXPECT_LE(g.min_gap(t1, t2, t3), kMargin) << what << " said colliding";
    }
  }
}

void check_accessibility(const CaseRun& r, const Geometry& g) {
  ASSERT_EQ(r.collision.cusps.size(), r.cases.cusps.size());
  ASSERT_EQ(r.collision.nodes.size(), r.cases.nodes.size());
  for (std::size_t i = 0; i < r.cases.cusps.size(); ++i)
    check_access(r, g, r.collision.cusps[i], r.cases.cusps[i].tight, "cusp " + std::to_string(i + 1));
  for (std::size_t i = 0; i < r.cases.nodes.size(); ++i) {
    check_access(r, g, r.collision.nodes[i][0], r.cases.nodes[i].first, "node " + std::to_string(i + 1));
    check_access(r, g, r.collision.nodes[i][1], r.cases.nodes[i].second, "node' " + std::to_string(i + 1));
  }
}

std::array<double, 3> path_point(const thom::PathSpec& p, double u) {
  const int k = std::min(static_cast<int>(u), static_cast<int>(p.waypoints.size()) - 2);
  const double t = u - k;
  std::array<double, 3> x{};
  for (int i = 0; i < 3; ++i) x[i] = (1 - t) * mid(p.waypoints[k][i]) + t * mid(p.waypoints[k + 1][i]);
  return x;
}

void check_paths(const CaseRun& r, const Geometry& g) {
  ASSERT_EQ(r.collision.paths.size(), r.spec().paths.size());
  for (std::size_t i = 0; i < r.spec().paths.size(); ++i) {
    const thom::PathSpec& spec = r.spec().paths[i];
    const thom::PathReport& rep = r.collision.paths[i];
    const double end = static_cast<double>(spec.waypoints.size() - 1);
    for (int s = 0; s <= 2000; ++s) {
      const double u = end * s / 2000;
      const auto x = path_point(spec, u);
      if (rep.collision == 0 || u < lo(rep.first_collision)) {
        EXPECT_GT(g.min_gap(x[0], x[1], x[2]), -kMargin) << spec.name << " collides at u = " << u;
      }
      const double d = g.det(x[1], x[2]);
      if (rep.singular == 0 && std::abs(d) > kDetMargin) {
        EXPECT_EQ(d > 0, rep.det_sign > 0) << spec.name << " det sign at u = " << u;
      }
    }
    if (rep.collision == 1) {
      const auto x = path_point(spec, hi(rep.first_collision));
      EXPECT_LE(g.min_gap(x[0], x[1], x[2]), kMargin) << spec.name << " does not collide where it is said to";
    }
    for (const thom::Interval& c : rep.crossings) {
      const auto a = path_point(spec, lo(c)), b = path_point(spec, hi(c));
      const double da = g.det(a[1], a[2]), db = g.det(b[1], b[2]);
      if (std::abs(da) > kDetMargin && std::abs(db) > kDetMargin) {
        EXPECT_LT(da * db, 0.0) << spec.name << " crossing [" << lo(c) << ", " << hi(c) << "]";
      }
    }
  }
}

double wrap(double v) { return v - 6.283185307179586 * std::round(v / 6.283185307179586); }

bool contains_mod(const thom::Interval& x, double v) {
  for (int k = -1; k <= 1; ++k)
    if (lo(x) <= v + k * 6.283185307179586 && v + k * 6.283185307179586 <= hi(x)) return true;
  return false;
}

// The certificate of a yes, checked from scratch.
void check_certificate(const CaseRun& r, const Geometry& g) {
  const thom::PostureReport& pc = r.collision.posture;
  ASSERT_EQ(pc.verdict, thom::PostureVerdict::Yes) << pc.reason;
  const bool three = r.collision.dimension == 3;
  const L x2 = mid(pc.first(1)), x3 = mid(pc.first(2)), y2 = mid(pc.second(1)), y3 = mid(pc.second(2));
  EXPECT_GT(std::hypot(wrap(double(x2 - y2)), wrap(double(x3 - y3))), 1e-6) << "the two points are one";
  EXPECT_LT(width(pc.second(1)) + width(pc.second(2)), 1e-9);
  // Same tip: in 2-D θ1 is free, so compare (ρ², z); in 3-D the tips themselves.
  const L t1 = three ? mid(pc.first(0)) : 0, u1 = three ? mid(pc.second(0)) : 0;
  const auto a = collision_oracle::tip(g.arm, t1, x2, x3), b = collision_oracle::tip(g.arm, u1, y2, y3);
  EXPECT_NEAR(double(a[0] * a[0] + a[1] * a[1]), double(b[0] * b[0] + b[1] * b[1]), 1e-12);
  EXPECT_NEAR(double(a[2]), double(b[2]), 1e-12);
  if (three) {
    EXPECT_NEAR(double(a[0]), double(b[0]), 1e-12);
    EXPECT_NEAR(double(a[1]), double(b[1]), 1e-12);
  }
  // The chain: from the first point's box to the second's, face to face, every box free
  // and of the certificate's det sign at samples.
  ASSERT_GE(pc.chain.size(), 1u);
  const int first = three ? 0 : 1;
  for (int k = first; k < 3; ++k) {
    EXPECT_TRUE(contains_mod(pc.chain.front()(k), mid(pc.first(k))));
    EXPECT_TRUE(contains_mod(pc.chain.back()(k), mid(pc.second(k))));
  }
  const thom::CollisionAnalysis& an = *r.analysis->collision();
  for (std::size_t i = 0; i + 1 < pc.chain.size(); ++i) {
    const Box<3>& p = pc.chain[i];
    const Box<3>& q = pc.chain[i + 1];
    bool face = false;
    for (int k = first; k < 3; ++k) {
      bool touch = hi(p(k)) == lo(q(k)) || hi(q(k)) == lo(p(k));
      if (an.wraps()[k])
        touch = touch || (hi(p(k)) == hi(an.domain()(k)) && lo(q(k)) == lo(an.domain()(k))) ||
                (hi(q(k)) == hi(an.domain()(k)) && lo(p(k)) == lo(an.domain()(k)));
      bool rest = true;
      for (int j = first; j < 3; ++j)
        if (j != k) rest = rest && std::max(lo(p(j)), lo(q(j))) < std::min(hi(p(j)), hi(q(j)));
      face = face || (touch && rest);
    }
    EXPECT_TRUE(face) << "chain boxes " << i << " and " << i + 1 << " share no face";
  }
  std::mt19937_64 rng(11);
  for (const Box<3>& b : pc.chain)
    for (int s = 0; s < 100; ++s) {
      auto u = [&](const thom::Interval& x) { return std::uniform_real_distribution<double>(lo(x), hi(x))(rng); };
      const double t1s = three ? u(b(0)) : u(thom::Interval(-3.14159, 3.14159)), t2 = u(b(1)), t3 = u(b(2));
      EXPECT_GT(g.min_gap(t1s, t2, t3), -kMargin) << "a chain box collides";
      const double d = g.det(t2, t3);
      if (std::abs(d) > kDetMargin) {
        EXPECT_EQ(d > 0, pc.det_sign > 0) << "a chain box has the wrong det sign";
      }
    }
}

TEST(CollisionCases, CaseE) {
  const auto r = run_case(kCases + "/collision_e.cfg");
  const Geometry g(*r);
  EXPECT_EQ(r->collision.dimension, 2);
  EXPECT_FALSE(r->collision.colliding.empty());
  check_paving(*r, g);
  check_accessibility(*r, g);
  check_paths(*r, g);
  for (const auto& c : r->collision.cusps) EXPECT_EQ(c.verdict, Access::Free);
  check_certificate(*r, g);  // near a free cusp the answer must be a certified yes
}

TEST(CollisionCases, InaccessibleCusp) {
  const auto r = run_case(kCases + "/collision_inaccessible.cfg");
  const Geometry g(*r);
  check_paving(*r, g);
  check_accessibility(*r, g);
  ASSERT_EQ(r->collision.cusps.size(), 4u);
  EXPECT_EQ(r->collision.cusps[3].verdict, Access::Colliding);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r->collision.cusps[i].verdict, Access::Free);
  check_certificate(*r, g);
}

TEST(CollisionCases, Blocked) {
  const auto r = run_case(kCases + "/collision_blocked.cfg", 4e-3);
  const Geometry g(*r);
  check_paving(*r, g);
  check_accessibility(*r, g);
  for (const auto& c : r->collision.cusps) EXPECT_EQ(c.verdict, Access::Colliding);
  if (r->collision.posture.verdict == thom::PostureVerdict::Yes) check_certificate(*r, g);
  EXPECT_NE(r->collision.posture.verdict, thom::PostureVerdict::NotAnalysed);
  std::printf("  blocked: %s\n", r->collision.posture.reason.c_str());
}

TEST(CollisionCases, ThreeDimensional) {
  const auto r = run_case(kCases + "/collision_3d.cfg", 4e-2);
  const Geometry g(*r);
  EXPECT_EQ(r->collision.dimension, 3);
  check_paving(*r, g);
  check_accessibility(*r, g);
  check_paths(*r, g);
  bool partly = false;
  for (const auto& c : r->collision.cusps) partly = partly || c.verdict == Access::PartlyFree;
  EXPECT_TRUE(partly) << "the bar should make one cusp collision-free for part of the theta1 range only";
  check_certificate(*r, g);
}

TEST(CollisionCases, PaperBisectionIsSoundToo) {
  const auto r = run_case(kCases + "/collision_e.cfg", 8e-3, 1);
  const Geometry g(*r);
  check_paving(*r, g);
}

// "No" is proved on a joint box that holds a fold but no cusp: checked by brute force
// (every inverse solution, by Newton on the oracle's tip, of sampled free points).
TEST(CollisionCases, NoPostureChangeProved) {
  const auto r = run_case(std::string(THOM_COLLISION_DATA) + "/no_posture_change.cfg");
  ASSERT_EQ(r->collision.posture.verdict, thom::PostureVerdict::No) << r->collision.posture.reason;
  const Geometry g(*r);
  check_paving(*r, g);
  const thom::Box<3>& dom = r->analysis->collision()->domain();
  std::mt19937_64 rng(5);
  int pairs_seen = 0;
  for (int s = 0; s < 300; ++s) {
    auto u = [&](const thom::Interval& x) { return std::uniform_real_distribution<double>(lo(x), hi(x))(rng); };
    const L x2 = u(dom(1)), x3 = u(dom(2));
    const auto target = collision_oracle::tip(g.arm, 0, x2, x3);
    const L rho2 = target[0] * target[0] + target[1] * target[1];
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        L y2 = lo(dom(1)) + (hi(dom(1)) - lo(dom(1))) * (a + 0.5L) / 6, y3 = lo(dom(2)) + (hi(dom(2)) - lo(dom(2))) * (b + 0.5L) / 6;
        for (int it = 0; it < 40; ++it) {  // Newton on (ρ², z) with central differences
          auto fv = [&](L p, L q) {
            const auto t = collision_oracle::tip(g.arm, 0, p, q);
            return std::array<L, 2>{t[0] * t[0] + t[1] * t[1] - rho2, t[2] - target[2]};
          };
          const L h = 1e-7L;
          const auto f0 = fv(y2, y3), fa = fv(y2 + h, y3), fb = fv(y2 - h, y3), fc = fv(y2, y3 + h), fd = fv(y2, y3 - h);
          const L j00 = (fa[0] - fb[0]) / (2 * h), j10 = (fa[1] - fb[1]) / (2 * h);
          const L j01 = (fc[0] - fd[0]) / (2 * h), j11 = (fc[1] - fd[1]) / (2 * h);
          const L det = j00 * j11 - j01 * j10;
          if (fabsl(det) < 1e-12L) break;
          y2 -= (j11 * f0[0] - j01 * f0[1]) / det;
          y3 -= (-j10 * f0[0] + j00 * f0[1]) / det;
        }
        if (!(lo(dom(1)) <= y2 && y2 <= hi(dom(1)) && lo(dom(2)) <= y3 && y3 <= hi(dom(2)))) continue;
        if (std::hypot(double(y2 - x2), double(y3 - x3)) < 1e-6) continue;
        const auto t = collision_oracle::tip(g.arm, 0, y2, y3);
        if (std::abs(double(t[0] * t[0] + t[1] * t[1] - rho2)) > 1e-10 || std::abs(double(t[2] - target[2])) > 1e-10) continue;
        if (g.min_gap(0, x2, x3) <= 0 || g.min_gap(0, y2, y3) <= 0) continue;
        ++pairs_seen;
        EXPECT_LT(g.det(double(x2), double(x3)) * g.det(double(y2), double(y3)), 0.0)
            << "two collision-free solutions of one position with one det sign: (" << double(x2) << ", " << double(x3)
            << ") and (" << double(y2) << ", " << double(y3) << ")";
      }
  }
  EXPECT_GT(pairs_seen, 0) << "the check found no second solution at all";
}

}  // namespace
}  // namespace collision_test
