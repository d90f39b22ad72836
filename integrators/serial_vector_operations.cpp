#include "integrators/serial_vector_operations.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>
#include <nvector/nvector_serial.h>

namespace floatdyn::sundials {
namespace {

using Map = Eigen::Map<Eigen::ArrayXd>;
using ConstMap = Eigen::Map<const Eigen::ArrayXd>;

Eigen::Index length(N_Vector v) { return static_cast<Eigen::Index>(NV_LENGTH_S(v)); }
Map array(N_Vector v) { return {NV_DATA_S(v), length(v)}; }
ConstMap read(N_Vector v) { return {NV_DATA_S(v), length(v)}; }

// z = a x + b y (z may be x or y).
void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  array(z) = a * read(x) + b * read(y);
}
void constant(sunrealtype c, N_Vector z) { array(z).setConstant(c); }
void product(N_Vector x, N_Vector y, N_Vector z) { array(z) = read(x) * read(y); }
void quotient(N_Vector x, N_Vector y, N_Vector z) { array(z) = read(x) / read(y); }
void scale(sunrealtype c, N_Vector x, N_Vector z) { array(z) = c * read(x); }
void absolute(N_Vector x, N_Vector z) { array(z) = read(x).abs(); }
void inverse(N_Vector x, N_Vector z) { array(z) = read(x).inverse(); }
void add_constant(N_Vector x, sunrealtype b, N_Vector z) { array(z) = read(x) + b; }
// z_i = 1 if |x_i| >= c, else 0.
void compare(sunrealtype c, N_Vector x, N_Vector z) { array(z) = (read(x).abs() >= c).cast<double>(); }

sunrealtype dot(N_Vector x, N_Vector y) { return (read(x) * read(y)).sum(); }
sunrealtype max_norm(N_Vector x) { return length(x) == 0 ? 0.0 : read(x).abs().maxCoeff(); }
sunrealtype minimum(N_Vector x) {
  return length(x) == 0 ? std::numeric_limits<double>::max() : read(x).minCoeff();
}
sunrealtype l1_norm(N_Vector x) { return read(x).abs().sum(); }
// sum_i (x_i w_i)^2, and the same over the i with id_i > 0.
sunrealtype weighted_square_sum(N_Vector x, N_Vector w) { return (read(x) * read(w)).square().sum(); }
sunrealtype weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  return ((read(id) > 0.0).select(read(x) * read(w), 0.0)).square().sum();
}
// sqrt(sum (x_i w_i)^2 / n), the weighted root mean square norm of the error tests.
sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}
sunrealtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_mask(x, w, id) / static_cast<double>(length(x)));
}
sunrealtype wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

// Fused: z = sum_k c_k X_k. z may be any X_k: when it is one of X_1.., element by element (each element read
// before it is written); otherwise one vectorised pass per term (z = c_0 X_0 may be in place).
int linear_combination(int count, sunrealtype* c, N_Vector* X, N_Vector z) {
  if (count < 1) return -1;
  bool aliased = false;
  for (int k = 1; k < count; ++k) aliased = aliased || NV_DATA_S(X[k]) == NV_DATA_S(z);
  if (!aliased) {
    array(z) = c[0] * read(X[0]);
    for (int k = 1; k < count; ++k) array(z) += c[k] * read(X[k]);
    return 0;
  }
  const Eigen::Index n = length(z);
  double* out = NV_DATA_S(z);
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = c[0] * NV_DATA_S(X[0])[i];
    for (int k = 1; k < count; ++k) sum += c[k] * NV_DATA_S(X[k])[i];
    out[i] = sum;
  }
  return 0;
}
// The operations on k vectors at once, one vector at a time: each(k) for k < count; SUNDIALS' -1 for count < 1.
template <class Each>
int for_each_vector(int count, Each each) {
  if (count < 1) return -1;
  for (int k = 0; k < count; ++k) each(k);
  return 0;
}
// Z_k = a_k x + Y_k.
int scale_add_multi(int count, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  return for_each_vector(count, [&](int k) { array(Z[k]) = a[k] * read(x) + read(Y[k]); });
}
// d_k = x . Y_k.
int dot_multi(int count, N_Vector x, N_Vector* Y, sunrealtype* d) {
  return for_each_vector(count, [&](int k) { d[k] = dot(x, Y[k]); });
}
// Z_k = a X_k + b Y_k.
int linear_sum_array(int count, sunrealtype a, N_Vector* X, sunrealtype b, N_Vector* Y, N_Vector* Z) {
  return for_each_vector(count, [&](int k) { linear_sum(a, X[k], b, Y[k], Z[k]); });
}
// Z_k = c_k X_k.
int scale_array(int count, sunrealtype* c, N_Vector* X, N_Vector* Z) {
  return for_each_vector(count, [&](int k) { scale(c[k], X[k], Z[k]); });
}
int constant_array(int count, sunrealtype c, N_Vector* Z) {
  return for_each_vector(count, [&](int k) { constant(c, Z[k]); });
}
int wrms_norm_array(int count, N_Vector* X, N_Vector* W, sunrealtype* norms) {
  return for_each_vector(count, [&](int k) { norms[k] = wrms_norm(X[k], W[k]); });
}
int wrms_norm_mask_array(int count, N_Vector* X, N_Vector* W, N_Vector id, sunrealtype* norms) {
  return for_each_vector(count, [&](int k) { norms[k] = wrms_norm_mask(X[k], W[k], id); });
}

}  // namespace

void install_serial_operations(N_Vector v) {
  if (!v || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
    throw std::invalid_argument("install_serial_operations: not a serial N_Vector");
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvcompare = compare;
  ops->nvdotprod = dot;
  ops->nvdotprodlocal = dot;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
  ops->nvl1norm = l1_norm;
  ops->nvl1normlocal = l1_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvwl2norm = wl2_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_mask;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodmulti = dot_multi;
  ops->nvdotprodmultilocal = dot_multi;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = constant_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
  ops->nvwrmsnormmaskvectorarray = wrms_norm_mask_array;
}

}  // namespace floatdyn::sundials
