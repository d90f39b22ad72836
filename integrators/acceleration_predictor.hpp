// The first guess of a step's end acceleration a1 for the Newmark-family integrators, extrapolated from the
// accelerations of the last accepted steps, with the extrapolation's order chosen by how well each order
// would have predicted the recent steps.
//
// With a history a(t_0), a(t_-1), ..., a(t_-k) (t_0 the step's start), order k is the Lagrange polynomial
// through those k + 1 points evaluated at t_0 + h:
//     order 0: a1 = a0
//     order 1: a1 = a0 + (h / h_-1) (a0 - a_-1)                         (equal steps: 2 a0 - a_-1)
//     order 2, equal steps: a1 = 3 a0 - 3 a_-1 + a_-2; order 3: 4 a0 - 6 a_-1 + 4 a_-2 - a_-3
// For a smooth motion the error of order k is O(h^(k+1)) in a1, so the first Newton correction
// beta h^2 (a1 - a1_pred) falls with the order. A component that the step hardly resolves (omega h near 1,
// the axial ringing of a mooring line at h = 5 ms) is amplified instead: the weights sum in magnitude to
// 2^(k+1) - 1, so a high order can be worse than a low one. Which wins depends on the model and the step,
// so the predictor measures it: after every accepted step it scores each order by the weighted max-norm
// of the error it would have made, |beta h^2 (a1 - a1_k)_i| / (1 + |q1_i|) (the Newton test's weighting),
// averaged over the recent steps (exponential weight 0.9 per step), and the next step uses the order with
// the lowest score. Only orders whose history is complete are candidates; the history restarts at
// reset() (initialise, an event). The guess changes the number of iterations, not the converged answer:
// Newton's answer is within its tolerance whatever the start.
#pragma once

#include <array>

#include <Eigen/Core>

namespace floatdyn {

class AccelerationPredictor {
 public:
  static constexpr int max_order = 3;

  // max_order_used in [0, max_order]: the highest order the predictor may choose (1: linear
  // extrapolation always, once a step is known).
  explicit AccelerationPredictor(int max_order_used = max_order);
  // Forgets the history (the next prediction is a1 = a0).
  void reset();
  // The guess of a1 for the step of length h from a state whose acceleration is a0.
  void predict(const Eigen::VectorXd& a0, double h, Eigen::VectorXd& a1) const;
  // After an accepted step of length h from acceleration a0 to a1 (q1 its end position, beta the scheme's
  // beta): scores every order on it, then makes a0 part of the history.
  void accept(const Eigen::VectorXd& a0, const Eigen::VectorXd& a1, const Eigen::VectorXd& q1, double h,
              double beta);

  int order() const { return order_; }          // the order the next prediction uses
  int available_order() const { return count_; }  // the highest order the history allows now
  // a1 extrapolated with order k (k <= available_order()) for a step h from a0: sum_j w_j a(t_-j).
  void extrapolate(int k, const Eigen::VectorXd& a0, double h, Eigen::VectorXd& out) const;

 private:
  using Weights = std::array<double, max_order + 1>;
  const Eigen::VectorXd& history(int j) const;  // a(t_-j), j = 1 .. count_
  Weights weights(int k, double h) const;        // w_j of order k's extrapolation to t_0 + h
  // sum_j w_j a(t_-j) as one expression (a single vectorised pass wherever it is assigned or reduced).
  auto extrapolation(int k, const Weights& w, const Eigen::VectorXd& a0) const {
    // Four terms whatever k: the orders above k weigh a0 by zero (k <= count_ is checked by the callers).
    const double w1 = k >= 1 ? w[1] : 0.0, w2 = k >= 2 ? w[2] : 0.0, w3 = k >= 3 ? w[3] : 0.0;
    const Eigen::VectorXd& h1 = k >= 1 ? history(1) : a0;
    const Eigen::VectorXd& h2 = k >= 2 ? history(2) : a0;
    const Eigen::VectorXd& h3 = k >= 3 ? history(3) : a0;
    return (w[0] * a0.array() + w1 * h1.array() + w2 * h2.array() + w3 * h3.array()).matrix();
  }

  std::array<Eigen::VectorXd, max_order> past_;  // ring of the accelerations at the last steps' starts
  std::array<double, max_order> past_h_{};        // the lengths of those steps (past_h_[j - 1]: t_-j+1 - t_-j)
  int newest_ = 0;                                // ring index of a(t_-1)
  int count_ = 0;                                 // how many past accelerations are held
  std::array<double, max_order + 1> score_{};     // recent weighted error of each order
  int order_ = 0;
  int max_order_used_ = max_order;
  Eigen::ArrayXd weight_;  // 1 / (1 + |q1_i|), the scores' weighting
};

}  // namespace floatdyn
