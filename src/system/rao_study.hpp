// Response amplitude operators from regular-wave runs (paper case 3): for each wave period the model runs in a
// regular wave of the given height; after the ramp and the transient, a least-squares harmonic fit gives the
// amplitude and phase of each platform coordinate and each line's fairlead tension.
//
// RAO amplitude = response amplitude / wave amplitude (H/2): m/m, rad/m, N/m. Phase = phase of the response's
// first harmonic minus that of the wave elevation at the origin, in (-pi, pi] (positive: the response leads).
#pragma once

#include <string>
#include <vector>

#include "src/io/model_description.hpp"

namespace floatdyn {

struct RaoSettings {
  double height = 0.0;         // m, wave height H
  double heading = 0.0;        // rad
  int ramp_periods = 3;        // ramp-in time in wave periods
  int transient_periods = 12;  // periods discarded after the ramp
  int fit_periods = 10;        // periods fitted
  int samples_per_period = 40; // output instants per period (rounded to whole time steps)
  int threads = 0;             // 0: all cores
};

struct RaoPoint {
  double period = 0.0;                     // s
  std::vector<double> amplitude;           // per response, per unit wave amplitude
  std::vector<double> phase;               // rad
  std::vector<double> mean;                // per response, absolute units
  std::vector<double> second_harmonic;     // per response, amplitude of the 2 w component / wave amplitude
};

struct RaoTable {
  std::vector<std::string> responses;      // surge, sway, heave, roll, pitch, yaw, then <line>_tension
  std::vector<std::string> units;          // of amplitude per metre of wave amplitude
  std::vector<RaoPoint> points;
};

RaoTable run_raos(const ModelDescription& model, const std::vector<double>& periods, const RaoSettings& settings);

}  // namespace floatdyn
