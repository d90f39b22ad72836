#include "models/waves/wave_synthesis.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "models/waves/dispersion.hpp"

namespace floatdyn {

FrequencyBand default_band(const WaveSpectrum& spectrum) {
  return {spectrum.energy_quantile(0.001), spectrum.energy_quantile(0.995)};
}

std::vector<double> equal_energy_edges(const WaveSpectrum& spectrum, FrequencyBand band, int count) {
  if (count < 1) throw std::invalid_argument("equal_energy_edges: the number of bins must be >= 1");
  const double bin_energy = spectrum.moment(0, band.f_min, band.f_max) / static_cast<double>(count);  // m^2
  std::vector<double> edges(static_cast<std::size_t>(count) + 1);
  edges.front() = band.f_min;
  for (std::size_t i = 1; i < edges.size() - 1; ++i) edges[i] = spectrum.frequency_at_energy(edges[i - 1], bin_energy);
  edges.back() = band.f_max;
  return edges;
}

double unit_interval(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1p-53; }

std::vector<WaveComponent> synthesize(const WaveSpectrum& spectrum, const SynthesisSettings& settings,
                                      double depth, double g) {
  if (settings.count < 1) throw std::invalid_argument("synthesize: the number of components must be >= 1");
  if (!(settings.jitter >= 0.0 && settings.jitter <= 1.0))
    throw std::invalid_argument("synthesize: jitter must be in [0, 1]");
  FrequencyBand band{settings.f_min, settings.f_max};
  if (band.f_min <= 0.0 || band.f_max <= 0.0) {
    const FrequencyBand d = default_band(spectrum);
    if (band.f_min <= 0.0) band.f_min = d.f_min;
    if (band.f_max <= 0.0) band.f_max = d.f_max;
  }
  if (!(band.f_max > band.f_min) || !std::isfinite(band.f_max))
    throw std::invalid_argument("synthesize: needs 0 < f_min < f_max < infinity");
  const double energy = spectrum.moment(0, band.f_min, band.f_max);  // m^2
  if (!(energy > 0.0)) throw std::invalid_argument("synthesize: the spectrum has no energy in the band");

  const std::size_t n = static_cast<std::size_t>(settings.count);
  std::mt19937_64 engine(settings.seed);
  std::vector<double> phase(n);
  for (double& p : phase) p = 2.0 * std::numbers::pi * unit_interval(engine());

  std::vector<double> frequency(n), amplitude(n);  // Hz, m
  if (settings.spacing == FrequencySpacing::equal) {
    const double df = (band.f_max - band.f_min) / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double jitter = settings.jitter > 0.0 ? settings.jitter * (unit_interval(engine()) - 0.5) : 0.0;
      frequency[i] = band.f_min + (static_cast<double>(i) + 0.5 + jitter) * df;
      amplitude[i] = std::sqrt(2.0 * spectrum.density(frequency[i]) * df);  // a_i = sqrt(2 S(f_i) df)
    }
  } else {
    const std::vector<double> edges = equal_energy_edges(spectrum, band, settings.count);
    const double bin_energy = energy / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      frequency[i] = spectrum.moment(1, edges[i], edges[i + 1]) / spectrum.moment(0, edges[i], edges[i + 1]);
      amplitude[i] = std::sqrt(2.0 * bin_energy);  // a_i^2 / 2 = E / N
    }
  }

  std::vector<WaveComponent> components(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double omega = 2.0 * std::numbers::pi * frequency[i];
    components[i] = {amplitude[i], omega, wave_number(omega, depth, g), phase[i], settings.heading};
  }
  return components;
}

}  // namespace floatdyn
