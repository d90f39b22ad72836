#include "models/hydro/wave_excitation.hpp"

#include <cmath>

namespace floatdyn {

WaveExcitation::WaveExcitation(const ExcitationTable& table, const WaveField& waves, double x0, double y0)
    : settings_(waves.settings()), ramp_source_(waves.settings(), {}) {
  for (const WaveComponent& c : waves.components()) {
    const double k = c.wave_number;
    const std::complex<double> A = std::polar(c.amplitude, -(k * (x0 * std::cos(c.heading) + y0 * std::sin(c.heading)) + c.phase));
    loads_.push_back(A * excitation_at(table, c.omega, c.heading));
    omega_.push_back(c.omega);
  }
}

Vector6 WaveExcitation::force(double t) const {
  Vector6 f = Vector6::Zero();
  for (std::size_t j = 0; j < loads_.size(); ++j) {
    const std::complex<double> e = std::polar(1.0, omega_[j] * t);  // e^{i w t}
    for (int i = 0; i < 6; ++i) f[i] += (loads_[j][i] * e).real();
  }
  return f * ramp_source_.ramp(t);
}

}  // namespace floatdyn
