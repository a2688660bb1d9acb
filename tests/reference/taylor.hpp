// Forward-mode automatic differentiation in two variables: a Taylor polynomial in
// (h2, h3) of total degree ≤ N about a point θ, truncated. Sums and products of
// truncated series are exact (no approximation, only the rounding of T), so every
// partial derivative up to order N comes out exactly as the chain rule gives it.
//
// Coefficient c(i, j) multiplies h2^i h3^j; the partial derivative ∂^(i+j)/∂θ2^i ∂θ3^j
// is i! j! c(i, j). Differentiating lowers the exact order by one; `order` tracks it.
#pragma once

#include <algorithm>
#include <array>

namespace reference {

template <class T, int N>
class Taylor {
 public:
  static constexpr int kSize = (N + 1) * (N + 2) / 2;

  Taylor() { c_.fill(T(0)); }
  /// A constant (exact to every order).
  explicit Taylor(const T& v) : Taylor() { c_[0] = v; }

  /// cos(θ_var + h) and sin(θ_var + h) (var 0 is θ2, 1 is θ3), from cos θ and sin θ.
  static Taylor cos_seed(const T& c, const T& s, int var) { return seed(c, s, var, true); }
  static Taylor sin_seed(const T& c, const T& s, int var) { return seed(c, s, var, false); }

  int order() const { return order_; }
  const T& coeff(int i, int j) const { return c_[index(i, j)]; }
  T& coeff(int i, int j) { return c_[index(i, j)]; }
  const T& value() const { return c_[0]; }
  /// ∂/∂θ_var at the point.
  const T& slope(int var) const { return var == 0 ? coeff(1, 0) : coeff(0, 1); }

  /// ∂/∂θ_var as a series (exact to one order less).
  Taylor derivative(int var) const {
    Taylor d;
    d.order_ = std::max(order_ - 1, 0);
    for (int n = 1; n <= order_; ++n)
      for (int j = 0; j <= n; ++j) {
        const int i = n - j;
        const int k = var == 0 ? i : j;
        if (k == 0) continue;
        if (var == 0)
          d.coeff(i - 1, j) = T(k) * coeff(i, j);
        else
          d.coeff(i, j - 1) = T(k) * coeff(i, j);
      }
    return d;
  }

  Taylor& operator+=(const Taylor& o) {
    for (int k = 0; k < kSize; ++k) c_[k] += o.c_[k];
    order_ = std::min(order_, o.order_);
    return *this;
  }
  Taylor& operator-=(const Taylor& o) {
    for (int k = 0; k < kSize; ++k) c_[k] -= o.c_[k];
    order_ = std::min(order_, o.order_);
    return *this;
  }
  Taylor& operator*=(const T& s) {
    for (T& v : c_) v *= s;
    return *this;
  }
  friend Taylor operator+(Taylor a, const Taylor& b) { return a += b; }
  friend Taylor operator-(Taylor a, const Taylor& b) { return a -= b; }
  friend Taylor operator-(Taylor a) { return a *= T(-1); }
  friend Taylor operator*(Taylor a, const T& s) { return a *= s; }
  friend Taylor operator*(const T& s, Taylor a) { return a *= s; }
  friend Taylor operator+(Taylor a, const T& s) { a.c_[0] += s; return a; }
  friend Taylor operator-(Taylor a, const T& s) { a.c_[0] -= s; return a; }

  /// The Cauchy product, truncated at the smaller exact order.
  friend Taylor operator*(const Taylor& a, const Taylor& b) {
    Taylor p;
    p.order_ = std::min(a.order_, b.order_);
    for (int na = 0; na <= p.order_; ++na)
      for (int ja = 0; ja <= na; ++ja) {
        const T& ca = a.coeff(na - ja, ja);
        if (ca == 0) continue;
        for (int nb = 0; na + nb <= p.order_; ++nb)
          for (int jb = 0; jb <= nb; ++jb)
            p.coeff(na - ja + nb - jb, ja + jb) += ca * b.coeff(nb - jb, jb);
      }
    return p;
  }

 private:
  static int index(int i, int j) {
    const int n = i + j;
    return n * (n + 1) / 2 + j;
  }

  // cos(θ + h) = c·cos h − s·sin h, sin(θ + h) = s·cos h + c·sin h, with the series
  // cos h = Σ (−1)^m h^(2m)/(2m)!, sin h = Σ (−1)^m h^(2m+1)/(2m+1)!.
  static Taylor seed(const T& c, const T& s, int var, bool is_cos) {
    Taylor t;
    T factorial(1);
    for (int n = 0; n <= N; ++n) {
      if (n > 0) factorial *= T(n);
      const bool even = n % 2 == 0;
      const T sign = ((n / 2) % 2 == 0) ? T(1) : T(-1);
      // h^n coefficient of cos h (even n) or sin h (odd n)
      const T series = sign / factorial;
      T v = is_cos ? (even ? c * series : -s * series) : (even ? s * series : c * series);
      if (var == 0)
        t.coeff(n, 0) = v;
      else
        t.coeff(0, n) = v;
    }
    return t;
  }

  std::array<T, kSize> c_;
  int order_ = N;
};

}  // namespace reference
