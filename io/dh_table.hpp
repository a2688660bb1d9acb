// A robot given as the Denavit–Hartenberg table of its first three joints (config
// section [dh], io/FORMAT.md), converted to thom's seven parameters.
//
// thom's chain, from the frame on joint axis 1 at the foot of the common normal of
// axes 1 and 2 (θ1 = 0):
//   P = RotX(α2') TransX(d2) RotZ(θ2) TransZ(−r2) RotX(α3') TransX(d3) RotZ(θ3) TransZ(r3)·(d4,0,0),
//   α2' = π/2 − β2, α3' = −π/2 + β3.
// Classic (distal) rows i: T_i = RotZ(q_i + θ_i) TransZ(d_i) TransX(a_i) RotX(α_i), tool
//   point `tip` in frame 3. Modified (Craig) rows i: T_i = RotX(α_{i−1}) TransX(a_{i−1})
//   RotZ(q_i + θ_i) TransZ(d_i), row i holding (a_{i−1}, α_{i−1}, d_i, θ_i), tip in frame 3.
// Since TransX and RotX commute, both chains read, after RotZ(q1 + θ1) TransZ(d1):
//   RotX(A1) TransX(a1) RotZ(q2 + θ2) TransZ(D2) RotX(A2) TransX(a2) RotZ(q3 + θ3)·w
// (classic: A1, a1 of row 1, D2 of row 2, A2, a2 of row 2, w = TransZ(d3) TransX(a3)
// RotX(α3)·tip; modified: A1, a1, D2 of row 2, A2, a2 of row 3, w = TransZ(d3)·tip), and
// with w = (ρ cos φ, ρ sin φ, w_z): RotZ(q3 + θ3)·w = RotZ(q3 + θ3 + φ) TransZ(w_z)·(ρ,0,0).
// Hence α2' = A1, d2 = a1, r2 = −D2, α3' = A2, d3 = a2, r3 = w_z, d4 = ρ,
// θ2 = q2 + θ2-offset, θ3 = q3 + θ3-offset + φ; joint 1's θ offset and q1 drop out
// (f = (ρ², z) is invariant under rotations about axis 1), its d (d1) moves the workspace
// along axis 1, and in the modified convention its a and α (a0, α0: where axis 1 is in
// the base frame) change nothing.
// The result is then normalised by four exact identities of the chain, so that
// d2, d3 ≥ 0 and β2, β3 ∈ (−π/2, π/2] (right angles stay exact: an orthogonal table gives
// β = 0 exactly):
//   a1 < 0:  TransX(−a) = RotZ(π) TransX(a) RotZ(π) gives d2 → −d2, α2' → −α2', θ2 → θ2 + π;
//   a2 < 0:  the same at axis 3: d3 → −d3, α3' → −α3', θ2 → θ2 + π, θ3 → θ3 + π;
//   α2' → α2' + π: the base axis reversed, RotX(π)·P: z → −z;
//   α3' → α3' + π: axis 3 reversed, θ3 → −θ3, r3 → −r3.
// So thom's joint angles are θ2 = q2 + c2 and θ3 = s3·q3 + c3 (s3 = ±1), and its z is
// s_z·(h − d1), h the tip's coordinate along axis 1 from the table's origin on it.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "arith/interval.hpp"
#include "model/parameters.hpp"

namespace thom {

/// An angle k·π/2 + rest: multiples of a right angle are exact.
struct DhAngle {
  int quarter_turns = 0;
  Interval rest{0.0};  // radians

  bool exact() const { return lo(rest) == 0.0 && hi(rest) == 0.0; }
  /// Enclosure in radians.
  Interval value() const;
  Interval cos() const;
  Interval sin() const;
  /// An approximation in radians (for choosing reductions and for printing).
  double approx() const;
  DhAngle operator-() const;
  DhAngle operator+(const DhAngle& o) const;
  static DhAngle right_angles(int k) { return {k, Interval(0.0)}; }
};

enum class DhConvention { Classic, Modified };

struct DhRow {
  Interval a{0.0};
  DhAngle alpha;
  Interval d{0.0};
  DhAngle theta;  // the joint's θ offset
};

struct DhTable {
  DhConvention convention = DhConvention::Classic;
  std::array<DhRow, 3> joints;
  std::array<Interval, 3> tip{Interval(0.0), Interval(0.0), Interval(0.0)};  // in frame 3
};

/// How thom's joint angles and workspace relate to the table's joint variables q and
/// its coordinate h along axis 1: θ2 = q2 + offset2, θ3 = sign3·q3 + offset3,
/// z = z_sign·(h − z_shift); ρ is the distance from axis 1 in both.
struct DhJointMap {
  DhAngle offset2, offset3;
  int sign3 = 1;
  int z_sign = 1;
  Interval z_shift{0.0};

  /// The table's joint variables enclosing thom's angles θ (q2 = θ2 − offset2, ...).
  Interval q2_of(const Interval& theta2) const;
  Interval q3_of(const Interval& theta3) const;
  Interval h_of(const Interval& z) const;
};

struct DhConversion {
  Parameters parameters;
  DhJointMap map;
};

/// A table thom cannot represent; `key` is the config key at fault (joint1..3, tip).
class DhError : public std::runtime_error {
 public:
  DhError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// The conversion described above. Refuses (DhError) a table whose structure is no 3R
/// thom can search for every robot of its box: the tip possibly on joint axis 3, joint
/// axes 1 and 2 (or 2 and 3) possibly the same line.
DhConversion convert_dh(const DhTable& table);

/// The tightest representation of a config value as a DhAngle: `degrees` multiplies by
/// π/180 (integer multiples of 90 exact), and in radians `pi`, `-pi/2`, `3*pi/2`, ...
/// (k·π/m) are exact when they are multiples of π/2. Empty optional: not an angle.
struct DhAngleText {
  bool ok = false;
  DhAngle angle;
  std::string error;
};
DhAngleText parse_dh_angle(const std::string& text, bool degrees);

/// Splits "a, b, [c, d], e" at the commas outside brackets (fields trimmed).
std::vector<std::string> split_dh_fields(const std::string& text);

/// "theta2 = q2 + 3.14159265358979 (2 right angles)" and friends: the map, for people.
std::string describe(const DhJointMap& map);

}  // namespace thom
