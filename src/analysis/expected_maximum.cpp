#include "src/analysis/expected_maximum.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace floatdyn {

namespace {

double mean_of(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}

// Population standard deviation about `mean`.
double std_of(const std::vector<double>& x, double mean) {
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return x.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(x.size()));
}

}  // namespace

double mean_upcrossing_rate(const std::vector<double>& x, double dt) {
  if (x.size() < 2) return 0.0;
  const double mean = mean_of(x);
  long crossings = 0;
  for (size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < mean && x[i] >= mean) ++crossings;
  return static_cast<double>(crossings) / (dt * static_cast<double>(x.size() - 1));
}

ExpectedMaximum expected_maximum(const std::vector<double>& x, double dt, double duration) {
  ExpectedMaximum out;
  out.mean = mean_of(x);
  out.std = std_of(x, out.mean);
  out.upcrossing_rate = mean_upcrossing_rate(x, dt);
  const double crossings = out.upcrossing_rate * duration;  // nu0 T
  if (!(crossings > 1.0)) {
    out.expected_maximum = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const double root = std::sqrt(2.0 * std::log(crossings));
  out.expected_maximum = out.mean + out.std * (root + std::numbers::egamma / root);
  return out;
}

}  // namespace floatdyn
