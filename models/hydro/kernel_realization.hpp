// A state-space realization of a retardation kernel, so that the radiation memory becomes ordinary ODE
// states (the role of OpenFAST's SS_Fitting): K(t) ~ C e^{A t} B, and the convolution
//     mu(t) = int_0^t K(t - s) u(s) ds   is   mu = C z,  z' = A z + B u,  z(0) = 0.
//
// Method: the eigensystem realization algorithm (Kung 1978; Juang & Pappa 1985), a time-domain realization
// from samples h_k = K(k dt), k = 0 .. 2r. The Hankel matrices H0 = [h_{i+j}] and H1 = [h_{i+j+1}]
// (r x r) give, from the SVD H0 = U S V^T truncated to order n,
//     A_d = S^{-1/2} U^T H1 V S^{-1/2},   B = S^{1/2} (first row of V)^T,   C = (first row of U) S^{1/2},
// a discrete system with h_k ~ C A_d^k B. The continuous A is A_d's matrix logarithm over dt, taken on A_d's
// eigenvalues (A = Re(W diag(ln lambda) W^{-1}) / dt, a conjugate pair giving a conjugate pair); an
// eigenvalue outside the unit circle (an unstable mode, rare for a kernel that decays) is mirrored to
// 1 / conj(lambda) first, and a negative real one (a mode at the Nyquist frequency) is dropped to zero
// weight. B needs no conversion: K(k dt) = C e^{A k dt} B is what was fitted.
//
// The order is the smallest n <= max_order whose fit error, max_t |C e^{A t} B - K(t)| / max_t |K(t)| over
// the samples and the midpoints between them, is within the tolerance; if none is, the order with the
// least error. The error is reported with the fit.
//
// What the error means for a decay (measured on OC4, tests/app/test_potential_flow_oc4.cpp): an error of
// 0.5 % of max |K| is about as much of max |B| in the frequency domain, which is large where B is small. At the
// heave natural frequency (0.36 rad/s) B_33 is 2 % of its peak: the heave decay's radiation damping ratio
// comes out +54 % with a 3 % fit, -14 % with the default 0.5 %, +0.7 % with 0.3 %: not converging with the
// order. In pitch (0.23 rad/s) B_55 is ~1e-4 of its peak and no fit up to order 30 resolves it (the ratio
// comes out negative). For free decays use RadiationConvolution, which follows B there to its interpolation.
#pragma once

#include <functional>
#include <vector>

#include <complex>

#include <Eigen/Core>

namespace floatdyn {

struct KernelRealization {
  Eigen::MatrixXd A;      // 1/s, n x n
  Eigen::VectorXd B;      // n
  Eigen::RowVectorXd C;   // n
  double error = 0.0;     // max |K_fit - K| / max |K| (see the header)
  // A's eigenvalues p_i and the residues r_i = (C W)_i (W^{-1} B)_i, A = W diag(p) W^{-1}.
  Eigen::VectorXcd poles, residues;

  int order() const { return static_cast<int>(A.rows()); }
  double kernel(double t) const;  // C e^{A t} B = Re sum_i r_i e^{p_i t}
};

struct RealizationSettings {  // the defaults: OC4's kernels within 0.5 % of max |K| at orders 9-29
  double dt = 0.25;         // s, sample spacing (resolves up to pi / dt rad/s)
  double duration = 100.0;  // s, the kernel's support that is fitted (2 r dt)
  int max_order = 30;
  double tolerance = 0.005;  // of max |K|
};

// The realization of one order from the samples h_k = K(k dt) (at least 2 order + 1 samples).
KernelRealization realize_kernel(const std::vector<double>& samples, double dt, int order);

// The fit of the header: K evaluated at k dt / 2 for the samples and the error; kernel(t) for any t >= 0.
// std::invalid_argument for settings that give fewer than 4 samples or a kernel that is 0.
KernelRealization fit_kernel(const std::function<double(double)>& kernel, const RealizationSettings& settings);

}  // namespace floatdyn
