#include "collision/spec.hpp"

#include <cstdlib>

namespace thom {
namespace {
bool exactly_zero(const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; }
}  // namespace

bool on_axis1(const CapsuleSpec& c) {
  return exactly_zero(c.a[0]) && exactly_zero(c.a[1]) && exactly_zero(c.b[0]) && exactly_zero(c.b[1]);
}

bool CollisionSpec::uses_theta1() const {
  for (const auto& [i, j] : pairs) {
    const CapsuleSpec& a = solids[i];
    const CapsuleSpec& b = solids[j];
    if (moving(a) == moving(b)) continue;  // both fixed, or both turning with θ1
    if (!on_axis1(moving(a) ? b : a)) return true;
  }
  return false;
}

std::string CollisionSpec::pair_name(int pair) const {
  return solids[pairs[pair][0]].name + "/" + solids[pairs[pair][1]].name;
}

std::vector<std::array<int, 2>> default_pairs(const std::vector<CapsuleSpec>& solids) {
  std::vector<std::array<int, 2>> out;
  const int n = static_cast<int>(solids.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const CapsuleSpec& a = solids[i];
      const CapsuleSpec& b = solids[j];
      if (a.obstacle || b.obstacle) {
        if (moving(a) || moving(b)) out.push_back({i, j});
        continue;
      }
      const int da = static_cast<int>(a.body), db = static_cast<int>(b.body);
      if (std::abs(da - db) >= 2) out.push_back({i, j});
    }
  return out;
}

std::vector<CapsuleSpec> stick_figure(const Interval& d2, const Interval& d3, const Interval& d4,
                                      const Interval& r2, const Interval& r3, const Interval& radius) {
  UpwardRounding up;
  const Interval z(0.0);
  std::vector<CapsuleSpec> out;
  auto piece = [&](const char* name, Body body, const Vec3I& a, const Vec3I& b, const Interval& length) {
    if (exactly_zero(length)) return;
    CapsuleSpec c;
    c.name = name;
    c.body = body;
    c.a = a;
    c.b = b;
    c.radius = radius;
    c.stick = true;
    out.push_back(c);
  };
  // link1: from axis 1 along the common normal to axis 2.
  piece("link1_d2", Body::Link1, {z, z, z}, {d2, z, z}, d2);
  // link2 (origin on axis 2, z = axis 2): down axis 2 by r2, then along x by d3 to axis 3.
  piece("link2_r2", Body::Link2, {z, z, z}, {z, z, -r2}, r2);
  piece("link2_d3", Body::Link2, {z, z, -r2}, {d3, z, -r2}, d3);
  // link3 (origin on axis 3, z = axis 3): up axis 3 by r3, then along x by d4 to the tip.
  piece("link3_r3", Body::Link3, {z, z, z}, {z, z, r3}, r3);
  piece("link3_d4", Body::Link3, {z, z, r3}, {d4, z, r3}, d4);
  return out;
}

}  // namespace thom
