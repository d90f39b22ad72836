// Irregular sea: a wave spectrum turned into a sum of regular components with seeded random phases
// (MODEL §3), eta(x, t) = sum_i a_i cos(k_i (x cos b + y sin b) - w_i t + phase_i).
//
// Band [f_min, f_max]: by default the frequencies below which 0.1 % and 99.5 % of m0 lie (for JONSWAP
// gamma = 3.3 0.66 fp to 3.57 fp, gamma = 1 0.65 fp to 3.97 fp; the f^-5 tail is long, so the upper
// cut drops the most energy). The components then carry the band's energy, 99.4 % of m0.
//
// Frequency spacing, N components:
//   equal:        bins of width df = (f_max - f_min) / N, f_i at the bin centre plus jitter (u_i - 1/2) df,
//                 a_i = sqrt(2 S(f_i) df). Without jitter the wave groups repeat every 1/df seconds
//                 (eta(t + 1/df) is eta(t) with every phase shifted by the same 2 pi (f_min/df + 1/2)).
//   equal_energy: bin edges at equal cumulative energy, so every bin holds E/N with
//                 E = integral_{f_min}^{f_max} S df; f_i at the bin's energy centroid
//                 integral f S df / integral S df; a_i = sqrt(2 E / N).
//
// Random numbers, the same on every machine: std::mt19937_64 seeded with `seed` (its output sequence is
// fixed by the C++ standard), each 64-bit draw x mapped to u = (x >> 11) 2^-53 in [0, 1) exactly. The
// first N draws give the phases 2 pi u of the components in ascending frequency; with jitter the next
// N draws give the jitters (so the phases do not depend on the jitter setting).
#pragma once

#include <cstdint>
#include <vector>

#include "models/waves/wave_field.hpp"
#include "models/waves/wave_spectrum.hpp"

namespace floatdyn {

enum class FrequencySpacing { equal, equal_energy };

struct SynthesisSettings {
  int count = 200;       // N >= 1
  double f_min = 0.0;    // Hz; <= 0: the default band's lower end
  double f_max = 0.0;    // Hz; <= 0: the default band's upper end
  FrequencySpacing spacing = FrequencySpacing::equal;
  double jitter = 0.0;   // equal spacing: 0 (none) to 1 (anywhere in the bin); ignored for equal_energy
  std::uint64_t seed = 1;
  double heading = 0.0;  // rad, direction of travel of every component
};

struct FrequencyBand {
  double f_min;  // Hz
  double f_max;  // Hz
};

// The default band of the header comment.
FrequencyBand default_band(const WaveSpectrum& spectrum);

// The N + 1 bin edges of equal_energy spacing over the band, Hz: edge 0 = f_min, edge N = f_max,
// integral S df = E / N between neighbours.
std::vector<double> equal_energy_edges(const WaveSpectrum& spectrum, FrequencyBand band, int count);

// Uniform [0, 1) from one 64-bit draw: (x >> 11) 2^-53.
double unit_interval(std::uint64_t x);

// The components of the header comment, ascending in frequency, wave numbers from w^2 = g k tanh(k h)
// for depth h (m; infinite: deep) and g (m/s^2). std::invalid_argument for N < 1, jitter outside [0, 1],
// f_min >= f_max or a band with no energy.
std::vector<WaveComponent> synthesize(const WaveSpectrum& spectrum, const SynthesisSettings& settings,
                                      double depth, double g);

}  // namespace floatdyn
