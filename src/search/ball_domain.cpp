#include "search/ball_domain.hpp"

#include "arith/constants.hpp"
#include "search/pair_search.hpp"

namespace thom {

Box<4> BallDomain::box_covering(double d) {
  UpwardRounding up;
  const double p = hi(pi_interval()) + kMargin;
  return Box<4>(Interval(-p, p), Interval(-p, p), Interval(kRMin, max_r(d)), Interval(-kMargin, p));
}

double BallDomain::max_difference() { return kPiUp + kMargin; }

// |x+ − x−|² = 4r and max-norm ≤ δ ⇒ r ≤ δ²/2.
double BallDomain::max_r(double d) {
  static_assert(kCovered > kNearPairs, "the ball and pair searches must overlap");
  UpwardRounding up;
  return hi(Interval(0.5) * sqr(Interval(d)));
}

}  // namespace thom
