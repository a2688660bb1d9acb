// [solids], [obstacles], [collision] and [path NAME]: what they build and how bad input is
// refused (one ConfigError naming the line and key; thom_mpi turns it into exit status 2).
#include <gtest/gtest.h>

#include "collision/spec.hpp"
#include "io/job_config.hpp"

namespace collision_test {
namespace {

const std::string kArm = "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n";

thom::JobConfig parse(const std::string& text) { return thom::parse_config("t.cfg", text); }

void expect_error(const std::string& text, int line, const std::string& key, const std::string& part) {
  try {
    parse(text);
    FAIL() << "accepted:\n" << text;
  } catch (const thom::ConfigError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(CollisionConfig, StickFigureObstaclesAndDefaultPairs) {
  const thom::JobConfig c = parse(kArm + "[solids]\nlink_radius = 0.1\ntool = link3: 0.7 0 0, 0.9 0 0, [0.05, 0.06]\n"
                                         "[obstacles]\npost = 0 0 0.6, 0 0 3, 0.3\n[collision]\nprecision = 2e-3\n");
  ASSERT_TRUE(c.search.collision);
  const thom::CollisionSpec& s = *c.search.collision;
  std::vector<std::string> names;
  for (const auto& k : s.solids) names.push_back(k.name);
  // r3 = 0: no link3_r3 piece.
  EXPECT_EQ(names, (std::vector<std::string>{"tool", "link1_d2", "link2_r2", "link2_d3", "link3_d4", "post"}));
  EXPECT_TRUE(s.solids[0].radius.lower() <= 0.05 && s.solids[0].radius.upper() >= 0.06);
  EXPECT_DOUBLE_EQ(s.precision, 2e-3);
  // link1–link3 (link1_d2 with tool and link3_d4), and every moving capsule with the post.
  EXPECT_EQ(s.pairs.size(), 2u + 5u);
  EXPECT_FALSE(s.uses_theta1());  // the post is on axis 1
  const thom::JobConfig d = parse(kArm + "[obstacles]\nbar = 1 0 0, 1 1 0, 0.1\n[solids]\nlink_radius = 0.1\n");
  EXPECT_TRUE(d.search.collision->uses_theta1());
  const thom::JobConfig p = parse(kArm + "[solids]\nlink_radius = 0.1\n[path go]\nwaypoints = 0 0 0, 1 [1, 1.5] 2, 0 0 0\n");
  ASSERT_EQ(p.search.collision->paths.size(), 1u);
  EXPECT_EQ(p.search.collision->paths[0].waypoints.size(), 3u);
  EXPECT_GE(p.search.collision->paths[0].waypoints[1][1].upper(), 1.5);
  EXPECT_FALSE(parse(kArm).search.collision);
}

TEST(CollisionConfig, BadInputIsOneLine) {
  const std::string s = kArm + "[solids]\n";  // [solids] on line 6
  expect_error(s + "a = link1: 0 0 0, 1 0 0, -0.1\n", 7, "a", "negative radius");
  expect_error(s + "a = link4: 0 0 0, 1 0 0, 0.1\n", 7, "a", "unknown body 'link4'");
  expect_error(s + "a = link1: 0 0, 1 0 0, 0.1\n", 7, "a", "malformed point");
  expect_error(s + "a = link1: 0 0 0, 1 0 0\n", 7, "a", "expected 'x1 y1 z1, x2 y2 z2, RADIUS'");
  expect_error(s + "a = link1 0 0 0, 1 0 0, 0.1\n", 7, "a", "expected 'BODY:");
  expect_error(s + "a = link1: 0 0 x, 1 0 0, 0.1\n", 7, "a", "bad number");
  expect_error(s + "a = link1: 0 0 0, 1 0 0, 0.1\n[obstacles]\na = 0 0 0, 0 0 1, 0.1\n", 9, "a", "name already used");
  expect_error(s + "link1_d2 = link1: 0 0 0, 1 0 0, 0.1\nlink_radius = 0.1\n", 7, "link1_d2", "stick-figure");
  const std::string two = s + "a = link1: 0 0 0, 1 0 0, 0.1\nb = link3: 0 0 0, 1 0 0, 0.1\n[collision]\n";
  expect_error(two + "pairs = a c\n", 10, "pairs", "unknown solid 'c'");
  expect_error(two + "pairs = a a\n", 10, "pairs", "a pair of one solid with itself");
  expect_error(two + "pairs = a b, b a\n", 10, "pairs", "given twice");
  expect_error(two + "pairs = a\n", 10, "pairs", "malformed pair");
  expect_error(two + "precision = -1\n", 10, "precision", "");
  expect_error(two + "method = exact\n", 10, "method", "expected 'plane' or 'subsegments'");
  expect_error(two + "radius = 1\n", 10, "radius", "unknown key in [collision]");
  expect_error(two + "[path p]\nwaypoints = 0 0 0\n", 11, "waypoints", "at least two waypoints");
  expect_error(two + "[path p q]\nwaypoints = 0 0 0, 1 1 1\n", 10, "[path p q]", "path's name");
  expect_error(two + "[path p]\nvia = 0 0 0, 1 1 1\n", 11, "via", "unknown key");
  expect_error(kArm + "[sweep]\nd3 = [1, 2] / 2\n[obstacles]\np = 0 0 1, 0 0 2, 0.1\n[solids]\nlink_radius = 0.1\n", 6,
               "[sweep]", "not a sweep");
  expect_error(kArm + "[collision]\nprecision = 1e-3\n", 6, "[collision]", "no pair of capsules");
}

}  // namespace
}  // namespace collision_test
