// Interval matrices as Eigen scalars (src/arith/interval_eigen.hpp): whatever order Eigen
// sums in, the interval product must contain the product of every pair of point matrices
// drawn from its factors. (Eigen's `a * b` does not compile for interval matrices: Boost's
// catch-all interval constructor makes a matrix look like a scalar, so the scalar and the
// matrix product are ambiguous. `lazyProduct` is Eigen's product without that overload.) The point products are formed in MPFR (exact at 256 bits for
// these magnitudes, and rounded outward in any case).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "arith/interval_eigen.hpp"
#include "mpfr_interval.hpp"
#include "random_doubles.hpp"
#include "test_support.hpp"

namespace {

using thom::Interval;
using thom_test::CaseLog;
using thom_test::MpI;
using thom_test::RandomDoubles;
using thom_test::str;
using thom_test::upward;

constexpr int N = 4;
using IMat = thom::IMatrix<N>;
using IVec = thom::IVector<N>;
using PMat = Eigen::Matrix<double, N, N>;
using PVec = Eigen::Matrix<double, N, 1>;

double random_entry(RandomDoubles& r) {
  if (r.integer(0, 9) == 0) return 0.0;
  return r.sign() * r.binary(-10, 10);
}

Interval random_interval(RandomDoubles& r) {
  double a = random_entry(r);
  double b = r.integer(0, 3) == 0 ? a : random_entry(r);
  if (b < a) std::swap(a, b);
  return Interval(a, b, true);
}

// A point of x: an end point or a draw between them.
double point_in(RandomDoubles& r, const Interval& x) {
  switch (r.integer(0, 3)) {
    case 0: return thom::lo(x);
    case 1: return thom::hi(x);
    default: return std::clamp(thom::lo(x) + r.unit() * (thom::hi(x) - thom::lo(x)), thom::lo(x), thom::hi(x));
  }
}

template <int R, int C>
Eigen::Matrix<Interval, R, C> random_imatrix(RandomDoubles& r) {
  Eigen::Matrix<Interval, R, C> m;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = random_interval(r);
  return m;
}

template <int R, int C>
Eigen::Matrix<double, R, C> draw(RandomDoubles& r, const Eigen::Matrix<Interval, R, C>& m) {
  Eigen::Matrix<double, R, C> p;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) p(i, j) = point_in(r, m(i, j));
  return p;
}

// (a·b)(i, j) in MPFR.
template <int C>
MpI exact_entry(const PMat& a, const Eigen::Matrix<double, N, C>& b, int i, int j) {
  MpI s = MpI::point(0.0);
  for (int k = 0; k < N; ++k) s = s + MpI::point(a(i, k)) * MpI::point(b(k, j));
  return s;
}

// Every entry of the interval result holds the exact entry of the point product.
template <int C>
bool encloses_product(const Eigen::Matrix<Interval, N, C>& got, const PMat& a,
                      const Eigen::Matrix<double, N, C>& b) {
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < C; ++j)
      if (!thom_test::encloses(got(i, j), exact_entry(a, b, i, j))) return false;
  return true;
}

std::string first_entry(const IMat& m) { return "(0,0) = " + str(m(0, 0)); }

TEST(IntervalEigen, ProductsEnclosePointProducts) {
  RandomDoubles rnd(8128);
  CaseLog mm("IMatrix * IMatrix"), mv("IMatrix * IVector"), pm("mul(point matrix, IMatrix)"),
      pv("mul(point matrix, IVector)"), sums("IMatrix +/-");
  for (int trial = 0; trial < 1500; ++trial) {
    const IMat a = random_imatrix<N, N>(rnd), b = random_imatrix<N, N>(rnd);
    const IVec x = random_imatrix<N, 1>(rnd);
    const PMat p = draw(rnd, random_imatrix<N, N>(rnd));
    const auto [ab, ax, pb, px, sum, diff] = upward([&] {
      const IMat ab = a.lazyProduct(b);
      const IVec ax = a.lazyProduct(x);
      return std::tuple{ab, ax, thom::mul(p, b), thom::mul(p, x), IMat(a + b), IMat(a - b)};
    });
    for (int sel = 0; sel < 6; ++sel) {
      const PMat ap = draw(rnd, a), bp = draw(rnd, b);
      const PVec xp = draw(rnd, x);
      mm.check(encloses_product(ab, ap, bp), [&] { return first_entry(ab); });
      mv.check(encloses_product<1>(ax, ap, xp), [&] { return "A x: " + str(ax(0)); });
      pm.check(encloses_product(pb, p, bp), [&] { return first_entry(pb); });
      pv.check(encloses_product<1>(px, p, xp), [&] { return "P x: " + str(px(0)); });
      bool ok = true;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
          const MpI u = MpI::point(ap(i, j)), v = MpI::point(bp(i, j));
          ok = ok && thom_test::encloses(sum(i, j), u + v) && thom_test::encloses(diff(i, j), u - v);
        }
      sums.check(ok, [&] { return first_entry(sum); });
    }
  }
}

TEST(IntervalEigen, MidpointLiesInEveryEntry) {
  RandomDoubles rnd(496);
  CaseLog log("midpoint(IMatrix)");
  for (int trial = 0; trial < 5000; ++trial) {
    const IMat a = random_imatrix<N, N>(rnd);
    const PMat m = upward([&] { return thom::midpoint(a); });
    bool ok = true;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) ok = ok && thom::lo(a(i, j)) <= m(i, j) && m(i, j) <= thom::hi(a(i, j));
    log.check(ok, [&] { return first_entry(a); });
  }
}

}  // namespace
