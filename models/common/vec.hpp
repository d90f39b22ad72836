// Fixed-size vector and matrix types templated on the scalar (double, or Dual<N> for derivatives).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/common/dual.hpp"

namespace floatdyn {

template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T> using Vec6 = Eigen::Matrix<T, 6, 1>;
using Vector3 = Vec3<double>;
using Matrix3 = Mat3<double>;
using Vector6 = Vec6<double>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Number of derivative directions used for a rigid body's Jacobian: its 6 coordinates.
inline constexpr int body_dofs = 6;
using BodyDual = Dual<body_dofs>;

// The value parts of a vector of duals (identity for double).
template <class T, int R>
Eigen::Matrix<double, R, 1> values_of(const Eigen::Matrix<T, R, 1>& x) {
  Eigen::Matrix<double, R, 1> out;
  for (int i = 0; i < R; ++i) out[i] = value_of(x[i]);
  return out;
}

// A double vector promoted to scalar type T (constants in a dual computation).
template <class T, int R>
Eigen::Matrix<T, R, 1> promote(const Eigen::Matrix<double, R, 1>& x) {
  return x.template cast<T>();
}

}  // namespace floatdyn
