// Finite rotations by rotation vectors, templated on the scalar (double or Dual<N>).
//
// A rotation vector psi (rad) of angle a = |psi| about the axis psi / a gives (Rodrigues)
//
//     R = exp(S) = I + (sin a / a) S + ((1 - cos a) / a^2) S^2,     S = skew(psi)
//
// A variation dR = skew(dtheta) R (spatial spin dtheta) and the angular velocity omega (world) follow from
// the rotation vector's variation and rate through the tangent operator T (the left Jacobian of exp):
//
//     dtheta = T(psi) dpsi,   omega = T(psi) psi',   alpha = omega' = T(psi) psi'' + T'(psi, psi') psi'
//     T(psi) = I + ((1 - cos a) / a^2) S + ((a - sin a) / a^3) S^2
//     T^-1(psi) = I - S / 2 + ((1 - (a / 2) cot(a / 2)) / a^2) S^2
//
// T is singular only at a = 2 pi k (k >= 1); the right Jacobian is T(psi)^T = T(-psi). The coefficients
// are even functions of a, evaluated as functions of x = a^2: by their Taylor series for small x (where
// the closed forms cancel, and so that dual numbers never see sqrt(0)), by the closed forms otherwise.
// The logarithm psi = log(R) is unique for a < pi; it is taken from the skew part sin(a) n and the trace
// (cos a) and loses accuracy only close to a = pi, which the callers avoid (relative rotations of the two
// ends of one beam element; nodal rotation vectors kept small by re-basing).
#pragma once

#include <cmath>

#include "models/common/vec.hpp"

namespace floatdyn {

template <class T>
Mat3<T> skew(const Vec3<T>& w) {
  Mat3<T> S;
  S << T(0.0), -w[2], w[1],
       w[2], T(0.0), -w[0],
       -w[1], w[0], T(0.0);
  return S;
}

// The axial vector of the skew-symmetric part of A: (A - A^T) / 2 = skew(vee(A)).
template <class T>
Vec3<T> vee(const Mat3<T>& A) {
  return Vec3<T>(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)) * 0.5;
}

namespace rotation_detail {

// Below this x = a^2 the coefficient functions are taken from their Taylor series (12 terms: the remainder
// is below 1e-20 of the leading term).
inline constexpr double series_limit = 0.25;
inline constexpr int series_terms = 12;

// f_m(x) = sum_k (-1)^k x^k / (2k + m)!  (m = 1: sin a / a, m = 2: (1 - cos a) / a^2, m = 3: (a - sin a) / a^3),
// and its derivative with respect to x when derivative is true.
template <class T>
T alternating_series(const T& x, int m, bool derivative) {
  double coefficient[series_terms];
  double factorial = 1.0;
  for (int j = 2; j <= m; ++j) factorial *= j;
  for (int k = 0; k < series_terms; ++k) {
    coefficient[k] = ((k % 2 == 0) ? 1.0 : -1.0) / factorial;
    factorial *= (2.0 * k + m + 1.0) * (2.0 * k + m + 2.0);
  }
  T sum(0.0);
  if (derivative) {
    for (int k = series_terms - 1; k >= 1; --k) sum = sum * x + k * coefficient[k];
  } else {
    for (int k = series_terms - 1; k >= 0; --k) sum = sum * x + coefficient[k];
  }
  return sum;
}

}  // namespace rotation_detail

// sin a / a as a function of x = a^2.
template <class T>
T sinc_of_square(const T& x) {
  using std::sin;
  using std::sqrt;
  if (x < rotation_detail::series_limit) return rotation_detail::alternating_series(x, 1, false);
  const T a = sqrt(x);
  return sin(a) / a;
}

// (1 - cos a) / a^2 and its derivative d/dx, x = a^2.
template <class T>
T one_minus_cos_over_square(const T& x) {
  using std::cos;
  using std::sqrt;
  if (x < rotation_detail::series_limit) return rotation_detail::alternating_series(x, 2, false);
  return (1.0 - cos(sqrt(x))) / x;
}
template <class T>
T one_minus_cos_over_square_derivative(const T& x) {  // (a sin a - 2 (1 - cos a)) / (2 a^4)
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < rotation_detail::series_limit) return rotation_detail::alternating_series(x, 2, true);
  const T a = sqrt(x);
  return (a * sin(a) - 2.0 * (1.0 - cos(a))) / (2.0 * x * x);
}

// (a - sin a) / a^3 and its derivative d/dx, x = a^2.
template <class T>
T a_minus_sin_over_cube(const T& x) {
  using std::sin;
  using std::sqrt;
  if (x < rotation_detail::series_limit) return rotation_detail::alternating_series(x, 3, false);
  const T a = sqrt(x);
  return (a - sin(a)) / (a * x);
}
template <class T>
T a_minus_sin_over_cube_derivative(const T& x) {  // (a (1 - cos a) - 3 (a - sin a)) / (2 a^5)
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < rotation_detail::series_limit) return rotation_detail::alternating_series(x, 3, true);
  const T a = sqrt(x);
  return (a * (1.0 - cos(a)) - 3.0 * (a - sin(a))) / (2.0 * x * x * a);
}

// (1 - (a / 2) cot(a / 2)) / a^2, x = a^2: series 1/12 + x/720 + x^2/30240 + x^3/1209600 + x^4/47900160
// (from the Bernoulli numbers) below x = 1e-2, where the next term is below 1e-21.
template <class T>
T tangent_inverse_coefficient(const T& x) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < 1e-2) return (((x / 47900160.0 + 1.0 / 1209600.0) * x + 1.0 / 30240.0) * x + 1.0 / 720.0) * x + 1.0 / 12.0;
  const T h = sqrt(x) * 0.5;
  return (1.0 - h * cos(h) / sin(h)) / x;
}

// R = exp(skew(psi)).
template <class T>
Mat3<T> rotation_from_vector(const Vec3<T>& psi) {
  const T x = psi.squaredNorm();
  const Mat3<T> S = skew(psi);
  return Mat3<T>::Identity() + sinc_of_square(x) * S + one_minus_cos_over_square(x) * (S * S);
}

// T(psi), with dtheta = T dpsi and omega = T psi'.
template <class T>
Mat3<T> rotation_tangent(const Vec3<T>& psi) {
  const T x = psi.squaredNorm();
  const Mat3<T> S = skew(psi);
  return Mat3<T>::Identity() + one_minus_cos_over_square(x) * S + a_minus_sin_over_cube(x) * (S * S);
}

// T(psi)^-1.
template <class T>
Mat3<T> rotation_tangent_inverse(const Vec3<T>& psi) {
  const T x = psi.squaredNorm();
  const Mat3<T> S = skew(psi);
  return Mat3<T>::Identity() - 0.5 * S + tangent_inverse_coefficient(x) * (S * S);
}

// T'(psi, psi') psi', the part of the angular acceleration from the rate of T: with u = psi, w = psi',
// c2 = (1 - cos a)/a^2, c3 = (a - sin a)/a^3 and their x-derivatives c2', c3' (x = a^2, x' = 2 u.w),
//     T' w = 2 (u . w) (c2' u x w + c3' u x (u x w)) + c3 w x (u x w)       (S(w) w = 0)
template <class T>
Vec3<T> rotation_tangent_rate_times(const Vec3<T>& psi, const Vec3<T>& rate) {
  const T x = psi.squaredNorm();
  const Vec3<T> uxw = psi.cross(rate);
  const T xdot = 2.0 * psi.dot(rate);
  return xdot * (one_minus_cos_over_square_derivative(x) * uxw + a_minus_sin_over_cube_derivative(x) * psi.cross(uxw)) +
         a_minus_sin_over_cube(x) * rate.cross(uxw);
}

// psi = log(R) for a rotation matrix R of angle a < pi: psi = (a / sin a) vee(R), a = atan2(sin a, cos a),
// sin a = |vee(R)|, cos a = (trace R - 1) / 2. For sin^2 a < 0.25 and cos a > 0, a / sin a is the series
// asin(s) / s = sum_n (2n)! / (4^n (n!)^2 (2n + 1)) s^(2n) in s^2 (20 terms).
template <class T>
Vec3<T> rotation_vector_of(const Mat3<T>& R) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T> s_vec = vee(R);
  const T s2 = s_vec.squaredNorm();
  const T c = (R.trace() - 1.0) * 0.5;
  T ratio;
  if (s2 < 0.25 && c > 0.0) {
    double coefficient = 1.0;  // (2n)! / (4^n (n!)^2), then divided by 2n + 1
    double coefficients[20];
    for (int n = 0; n < 20; ++n) {
      coefficients[n] = coefficient / (2.0 * n + 1.0);
      coefficient *= (2.0 * n + 1.0) / (2.0 * n + 2.0);
    }
    ratio = T(0.0);
    for (int n = 19; n >= 0; --n) ratio = ratio * s2 + coefficients[n];
  } else {
    const T s = sqrt(s2);
    ratio = atan2(s, c) / s;
  }
  return ratio * s_vec;
}

}  // namespace floatdyn
