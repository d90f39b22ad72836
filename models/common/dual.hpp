// Forward-mode dual numbers: x = value + sum_k d_k eps_k with eps_j eps_k = 0.
//
// Models write their loads once, templated on the scalar type, and get exact derivatives by
// evaluating with Dual<N>: seeding coordinate j with direction (c_q, c_v, c_a) gives in one pass the
// column j of J = c_q dR/dq + c_v dR/dv + c_a dR/da. The derivatives are those of the analytic
// expressions, to rounding; tests check them against central finite differences.
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

namespace floatdyn {

template <int N>
struct Dual {
  using Derivatives = Eigen::Matrix<double, N, 1>;
  double v = 0.0;
  Derivatives d = Derivatives::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit from constants, as for double
  Dual(double value, const Derivatives& derivatives) : v(value), d(derivatives) {}
  // The k-th independent variable with the given value.
  static Dual variable(double value, int k) {
    Dual x(value);
    x.d[k] = 1.0;
    return x;
  }

  // The arithmetic loops over the derivatives by hand: Eigen's expression templates for these fixed-size
  // vectors were not inlined by GCC and took ~40 % of an irregular-sea run.
  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int k = 0; k < N; ++k) d[k] += o.d[k];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int k = 0; k < N; ++k) d[k] -= o.d[k];
    return *this;
  }
  Dual& operator*=(const Dual& o) {  // d(ab) = a db + b da
    for (int k = 0; k < N; ++k) d[k] = d[k] * o.v + o.d[k] * v;
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {  // d(a/b) = (da - (a/b) db) / b
    const double inv = 1.0 / o.v;
    const double ratio = v * inv;
    for (int k = 0; k < N; ++k) d[k] = (d[k] - o.d[k] * ratio) * inv;
    v = ratio;
    return *this;
  }
  Dual& operator+=(double o) { v += o; return *this; }
  Dual& operator-=(double o) { v -= o; return *this; }
  Dual& operator*=(double o) {
    v *= o;
    for (int k = 0; k < N; ++k) d[k] *= o;
    return *this;
  }
  Dual& operator/=(double o) { return *this *= 1.0 / o; }
};

template <int N> Dual<N> operator-(const Dual<N>& a) { return a * -1.0; }
template <int N> Dual<N> operator+(const Dual<N>& a) { return a; }
template <int N> Dual<N> operator+(Dual<N> a, const Dual<N>& b) { return a += b; }
template <int N> Dual<N> operator-(Dual<N> a, const Dual<N>& b) { return a -= b; }
template <int N> Dual<N> operator*(Dual<N> a, const Dual<N>& b) { return a *= b; }
template <int N> Dual<N> operator/(Dual<N> a, const Dual<N>& b) { return a /= b; }
template <int N> Dual<N> operator+(Dual<N> a, double b) { return a += b; }
template <int N> Dual<N> operator-(Dual<N> a, double b) { return a -= b; }
template <int N> Dual<N> operator*(Dual<N> a, double b) { return a *= b; }
template <int N> Dual<N> operator/(Dual<N> a, double b) { return a /= b; }
template <int N> Dual<N> operator+(double a, Dual<N> b) { return b += a; }
template <int N> Dual<N> operator-(double a, const Dual<N>& b) { return (b * -1.0) += a; }
template <int N> Dual<N> operator*(double a, Dual<N> b) { return b *= a; }
template <int N> Dual<N> operator/(double a, const Dual<N>& b) {
  const double inv = 1.0 / b.v;
  return chain(b, a * inv, -a * inv * inv);
}

template <int N> bool operator<(const Dual<N>& a, const Dual<N>& b) { return a.v < b.v; }
template <int N> bool operator>(const Dual<N>& a, const Dual<N>& b) { return a.v > b.v; }
template <int N> bool operator<=(const Dual<N>& a, const Dual<N>& b) { return a.v <= b.v; }
template <int N> bool operator>=(const Dual<N>& a, const Dual<N>& b) { return a.v >= b.v; }
template <int N> bool operator==(const Dual<N>& a, const Dual<N>& b) { return a.v == b.v; }
template <int N> bool operator!=(const Dual<N>& a, const Dual<N>& b) { return a.v != b.v; }
template <int N> bool operator<(const Dual<N>& a, double b) { return a.v < b; }
template <int N> bool operator>(const Dual<N>& a, double b) { return a.v > b; }
template <int N> bool operator<=(const Dual<N>& a, double b) { return a.v <= b; }
template <int N> bool operator>=(const Dual<N>& a, double b) { return a.v >= b; }
template <int N> bool operator<(double a, const Dual<N>& b) { return a < b.v; }
template <int N> bool operator>(double a, const Dual<N>& b) { return a > b.v; }
template <int N> bool operator<=(double a, const Dual<N>& b) { return a <= b.v; }
template <int N> bool operator>=(double a, const Dual<N>& b) { return a >= b.v; }

// f(a) with f' = df: the chain rule for every elementary function below.
template <int N> Dual<N> chain(const Dual<N>& a, double f, double df) {
  Dual<N> r(f);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * df;
  return r;
}

template <int N> Dual<N> sqrt(const Dual<N>& a) { const double s = std::sqrt(a.v); return chain(a, s, 0.5 / s); }
template <int N> Dual<N> sin(const Dual<N>& a) { return chain(a, std::sin(a.v), std::cos(a.v)); }
template <int N> Dual<N> cos(const Dual<N>& a) { return chain(a, std::cos(a.v), -std::sin(a.v)); }
template <int N> Dual<N> tan(const Dual<N>& a) { const double t = std::tan(a.v); return chain(a, t, 1.0 + t * t); }
template <int N> Dual<N> exp(const Dual<N>& a) { const double e = std::exp(a.v); return chain(a, e, e); }
template <int N> Dual<N> log(const Dual<N>& a) { return chain(a, std::log(a.v), 1.0 / a.v); }
template <int N> Dual<N> sinh(const Dual<N>& a) { return chain(a, std::sinh(a.v), std::cosh(a.v)); }
template <int N> Dual<N> cosh(const Dual<N>& a) { return chain(a, std::cosh(a.v), std::sinh(a.v)); }
template <int N> Dual<N> tanh(const Dual<N>& a) { const double t = std::tanh(a.v); return chain(a, t, 1.0 - t * t); }
template <int N> Dual<N> asinh(const Dual<N>& a) { return chain(a, std::asinh(a.v), 1.0 / std::sqrt(1.0 + a.v * a.v)); }
template <int N> Dual<N> atan(const Dual<N>& a) { return chain(a, std::atan(a.v), 1.0 / (1.0 + a.v * a.v)); }
template <int N> Dual<N> abs(const Dual<N>& a) { return a.v < 0.0 ? -a : a; }
template <int N> Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return Dual<N>(std::atan2(y.v, x.v), (y.d * x.v - x.d * y.v) / r2);
}
template <int N> Dual<N> pow(const Dual<N>& a, double p) {
  const double f = std::pow(a.v, p);
  return chain(a, f, p * std::pow(a.v, p - 1.0));
}

// The value part of a scalar, for branching and for quantities that need no derivative.
inline double value_of(double x) { return x; }
template <int N> double value_of(const Dual<N>& x) { return x.v; }

template <class T> struct is_dual : std::false_type {};
template <int N> struct is_dual<Dual<N>> : std::true_type {};

}  // namespace floatdyn

namespace Eigen {
template <int N>
struct NumTraits<floatdyn::Dual<N>> : NumTraits<double> {
  using Real = floatdyn::Dual<N>;
  using NonInteger = floatdyn::Dual<N>;
  using Nested = floatdyn::Dual<N>;
  using Literal = floatdyn::Dual<N>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 1 + N, AddCost = 1 + N, MulCost = 1 + 3 * N };
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<floatdyn::Dual<N>, double, BinaryOp> { using ReturnType = floatdyn::Dual<N>; };
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, floatdyn::Dual<N>, BinaryOp> { using ReturnType = floatdyn::Dual<N>; };
}  // namespace Eigen
