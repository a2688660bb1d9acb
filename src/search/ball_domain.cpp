#include "search/ball_domain.hpp"

#include "arith/constants.hpp"

namespace thom {

Box<4> BallDomain::box() {
  UpwardRounding up;
  const double p = hi(pi_interval()) + kMargin;
  const double rmax = hi(sqr(Interval(max_difference())) * Interval(0.5));
  return Box<4>(Interval(-p, p), Interval(-p, p), Interval(kRMin, rmax),
                Interval(-kMargin, p));
}

double BallDomain::max_difference() { return 3.1415926535897936 + kMargin; }

}  // namespace thom
