#include "decimal_oracle.hpp"

#include <mpfr.h>

namespace thom::samples {

std::pair<double, double> mpfr_enclosure(const std::string& decimal) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_strtofr(x, decimal.c_str(), nullptr, 10, MPFR_RNDD);
  const double l = mpfr_get_d(x, MPFR_RNDD);
  mpfr_strtofr(x, decimal.c_str(), nullptr, 10, MPFR_RNDU);
  const double h = mpfr_get_d(x, MPFR_RNDU);
  mpfr_clear(x);
  return {l, h};
}

int mpfr_compare(const std::string& a, const std::string& b) {
  // Decimals of up to ~60 digits and exponents within ±400 that differ, differ in far
  // fewer than 4000 bits: the correctly rounded values keep their order.
  mpfr_t x, y;
  mpfr_init2(x, 4000);
  mpfr_init2(y, 4000);
  mpfr_strtofr(x, a.c_str(), nullptr, 10, MPFR_RNDN);
  mpfr_strtofr(y, b.c_str(), nullptr, 10, MPFR_RNDN);
  const int c = mpfr_cmp(x, y);
  mpfr_clear(x);
  mpfr_clear(y);
  return c < 0 ? -1 : c > 0 ? 1 : 0;
}

}  // namespace thom::samples
