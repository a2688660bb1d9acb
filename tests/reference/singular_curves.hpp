// The singular curves S = {det Df = 0} on the torus, traced by marching squares: det Df
// is sampled (in double precision) on a periodic N×N grid, each grid edge with a sign
// change gets the point of S on it (root-finding along the edge), and each grid cell
// joins its points into segments. The segments follow S in order; their ends lie on S
// to double precision, which is all the oracle's detection needs (every reported root
// is then polished in MPFR).
//
// With `reduced` (only for r3 = β3 = 0, point_reading.hpp) the curves traced are
// {G = 0}, G = det Df / p_x: S without its internal-motion lines {p_x = 0}.
#pragma once

#include <array>
#include <vector>

#include "design.hpp"
#include "point_reading.hpp"

namespace reference {

struct SingularCurves {
  int grid = 0;
  double step = 0.0;                       // 2π / grid
  std::vector<Vec2<double>> points;        // on S; angles in [−π, π]
  std::vector<std::array<int, 2>> segments;  // pairs of indices into `points`
};

SingularCurves trace_singular_curves(const DesignValues<double>& p, int grid,
                                     bool reduced = false);

/// b − a on the torus, each coordinate in [−π, π).
Vec2<double> torus_difference(const Vec2<double>& a, const Vec2<double>& b);
/// Max-norm distance on the torus.
double torus_distance(const Vec2<double>& a, const Vec2<double>& b);

}  // namespace reference
