// The expected largest value of a stationary response over a duration T longer than its record, by
// Davenport's formula for a Gaussian process whose up-crossings of high levels are a Poisson stream
// (Davenport 1964, "Note on the distribution of the largest value of a random function with application to
// gust loading", Proc. ICE 28; DNV-RP-C205 (2021) 3.5.11):
//   E[x_max(T)] = mean + sigma ( sqrt(2 ln(nu0 T)) + gamma_E / sqrt(2 ln(nu0 T)) ),  gamma_E = 0.5772...
// with mean and standard deviation sigma of the record and nu0 its rate of up-crossings of the mean (1/s),
// counted on the record (for a Gaussian process Rice's sqrt(m2/m0) / (2 pi)). Line tensions are not quite
// Gaussian (the catenary stiffens with offset), so this is an estimate of the mean extreme, not a design
// value; its inputs are stored beside it.
#pragma once

#include <vector>

namespace floatdyn {

struct ExpectedMaximum {
  double mean = 0.0;               // of the record, the signal's unit
  double std = 0.0;                // of the record
  double upcrossing_rate = 0.0;    // nu0, 1/s: up-crossings of the mean / record duration
  double expected_maximum = 0.0;   // over `duration`; NaN when nu0 T <= 1 (no extreme statistics)
};

// Mean up-crossings per second of the samples x at spacing dt > 0.
double mean_upcrossing_rate(const std::vector<double>& x, double dt);

// Davenport's E[x_max] over `duration` seconds from the record x sampled at dt.
ExpectedMaximum expected_maximum(const std::vector<double>& x, double dt, double duration);

}  // namespace floatdyn
