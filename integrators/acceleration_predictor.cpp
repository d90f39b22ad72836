#include "integrators/acceleration_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace floatdyn {

namespace {

constexpr double score_memory = 0.9;  // weight of the earlier steps in an order's score

}  // namespace

AccelerationPredictor::AccelerationPredictor(int max_order_used) : max_order_used_(max_order_used) {
  if (max_order_used < 0 || max_order_used > max_order)
    throw std::invalid_argument("AccelerationPredictor: the order must be in [0, " + std::to_string(max_order) + "]");
  reset();
}

void AccelerationPredictor::reset() {
  count_ = 0;
  order_ = 0;
  score_.fill(std::numeric_limits<double>::quiet_NaN());  // NaN: not scored yet
}

const Eigen::VectorXd& AccelerationPredictor::history(int j) const {
  return past_[(newest_ - (j - 1) + max_order) % max_order];
}

AccelerationPredictor::Weights AccelerationPredictor::weights(int k, double h) const {
  // Nodes tau_0 = 0 (a0), tau_-j = -(h_-1 + ... + h_-j); the Lagrange weight of node j at tau = h is
  // w_j = prod_{m != j} (h - tau_m) / (tau_j - tau_m).
  std::array<double, max_order + 1> tau{};
  for (int j = 1; j <= k; ++j) tau[j] = tau[j - 1] - past_h_[(newest_ - (j - 1) + max_order) % max_order];
  Weights w{};
  for (int j = 0; j <= k; ++j) {
    w[j] = 1.0;
    for (int m = 0; m <= k; ++m)
      if (m != j) w[j] *= (h - tau[m]) / (tau[j] - tau[m]);
  }
  return w;
}

void AccelerationPredictor::extrapolate(int k, const Eigen::VectorXd& a0, double h, Eigen::VectorXd& out) const {
  if (k < 0 || k > count_)
    throw std::invalid_argument("AccelerationPredictor: order " + std::to_string(k) + " needs " +
                                std::to_string(k) + " past accelerations, " + std::to_string(count_) + " are held");
  out = extrapolation(k, weights(k, h), a0);
}

void AccelerationPredictor::predict(const Eigen::VectorXd& a0, double h, Eigen::VectorXd& a1) const {
  extrapolate(order_, a0, h, a1);
}

void AccelerationPredictor::accept(const Eigen::VectorXd& a0, const Eigen::VectorXd& a1,
                                   const Eigen::VectorXd& q1, double h, double beta) {
  // Score every order the history allows on this step: the weighted max-norm of the position error
  // beta h^2 (a1 - a1_k) its prediction would have left to Newton.
  weight_.resize(q1.size());
  weight_ = 1.0 / (1.0 + q1.array().abs());
  for (int k = 0; k <= count_; ++k) {  // count_ <= max_order_used_
    const double error =
        ((a1.array() - extrapolation(k, weights(k, h), a0).array()).abs() * weight_.array()).maxCoeff() * beta * h * h;
    score_[k] = std::isnan(score_[k]) ? error : score_memory * score_[k] + (1.0 - score_memory) * error;
  }
  // Then a0 joins the history, h its distance to the next step's start.
  newest_ = (newest_ + 1) % max_order;
  past_[newest_] = a0;
  past_h_[newest_] = h;
  if (count_ < max_order_used_) ++count_;
  // The next step: an order the history has just made possible is tried first (it has no score yet; for
  // a smooth motion it is the better one); otherwise the order with the lowest score.
  order_ = 0;
  for (int k = 1; k <= count_; ++k) {
    if (std::isnan(score_[k])) {
      order_ = k;
      break;
    }
    if (score_[k] < score_[order_]) order_ = k;
  }
}

}  // namespace floatdyn
