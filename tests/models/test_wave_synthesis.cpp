// Irregular-sea synthesis, elevation records, the FFT and the Welch estimator.
//
// Independent values: the closed-form Pierson-Moskowitz cumulative Hs^2/16 exp(-1.25 (Tp f)^-4); the
// dispersion relation itself; the C++ standard's requirement that the 10000th output of a
// default-seeded std::mt19937_64 is 9981545732273789042; the defining DFT sum; Parseval for a Hann
// window; and the statistics of Welch estimates (standard error about 1.03 / sqrt(K) per bin).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/common/fft.hpp"
#include "models/waves/dispersion.hpp"
#include "models/waves/elevation_record.hpp"
#include "models/waves/wave_field.hpp"
#include "models/waves/wave_spectrum.hpp"
#include "models/waves/wave_synthesis.hpp"
#include "models/waves/welch_psd.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double hs = 2.5;      // m
constexpr double tp = 9.0;      // s
constexpr double depth = 60.0;  // m
constexpr double g = 9.80665;   // m/s^2

WaveSettings settings() {
  WaveSettings s;
  s.depth = depth;
  return s;
}

double pm_cumulative(double f) { return hs * hs / 16.0 * std::exp(-1.25 / std::pow(tp * f, 4)); }

std::vector<double> elevation_series(const std::vector<WaveComponent>& cs, double dt, std::size_t n) {
  const WaveField field(settings(), cs);
  std::vector<double> eta(n);
  for (std::size_t k = 0; k < n; ++k) eta[k] = field.elevation(0.0, 0.0, static_cast<double>(k) * dt);
  return eta;
}

// The same series by rotating each component's phasor e^{i theta} by e^{-i w dt} per sample, restarted
// from cos/sin every 1024 samples (rounding drift < 1e-12): ten times faster, for long records.
std::vector<double> elevation_series_fast(const std::vector<WaveComponent>& cs, double dt, std::size_t n) {
  std::vector<double> eta(n, 0.0);
  for (const WaveComponent& c : cs) {
    const std::complex<double> step = std::polar(1.0, -c.omega * dt);
    std::complex<double> z;
    for (std::size_t k = 0; k < n; ++k) {
      z = k % 1024 == 0 ? std::polar(c.amplitude, c.phase - c.omega * static_cast<double>(k) * dt) : z * step;
      eta[k] += z.real();
    }
  }
  return eta;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0, sq = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) sq += (v - mean) * (v - mean);
  return sq / static_cast<double>(x.size());
}

double component_energy(const std::vector<WaveComponent>& cs) {  // sum a^2 / 2, m^2
  double e = 0.0;
  for (const WaveComponent& c : cs) e += 0.5 * c.amplitude * c.amplitude;
  return e;
}

}  // namespace

// ---- synthesis ---------------------------------------------------------------------------------------

TEST(WaveSynthesis, DefaultBandHoldsItsShareOfTheEnergy) {
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  const FrequencyBand band = default_band(pm);
  EXPECT_NEAR(pm_cumulative(band.f_min), 0.001 * hs * hs / 16.0, 1e-13 * hs * hs);
  EXPECT_NEAR(pm_cumulative(band.f_max), 0.995 * hs * hs / 16.0, 1e-13 * hs * hs);
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  const FrequencyBand jb = default_band(j);
  EXPECT_NEAR(j.moment(0, jb.f_min, jb.f_max), 0.994 * j.moment(0), 1e-12 * j.moment(0));
}

TEST(WaveSynthesis, EqualSpacingComponents) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  SynthesisSettings s;
  s.heading = 0.4;
  const std::vector<WaveComponent> cs = synthesize(j, s, depth, g);
  ASSERT_EQ(cs.size(), 200u);
  const FrequencyBand band = default_band(j);
  const double df = (band.f_max - band.f_min) / 200.0;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const double f = band.f_min + (static_cast<double>(i) + 0.5) * df;
    EXPECT_NEAR(cs[i].omega, 2.0 * pi * f, 1e-14 * cs[i].omega);
    EXPECT_NEAR(cs[i].amplitude, std::sqrt(2.0 * j.density(f) * df), 1e-15);
    const double k = cs[i].wave_number;
    EXPECT_NEAR(g * k * std::tanh(k * depth), cs[i].omega * cs[i].omega, 1e-13 * cs[i].omega * cs[i].omega);
    EXPECT_EQ(cs[i].heading, 0.4);
    EXPECT_GE(cs[i].phase, 0.0);
    EXPECT_LT(cs[i].phase, 2.0 * pi);
  }
  // Midpoint rule over the band: sum a^2/2 = sum S(f_i) df against integral S df.
  EXPECT_NEAR(component_energy(cs), j.moment(0, band.f_min, band.f_max), 2e-4 * j.moment(0));
}

// The time mean of eta^2 over one group period T = 1/df: the difference-frequency cross terms vanish
// exactly; the sum-frequency ones average to at most 1/(2 pi (f_i + f_j) T) ~ 1e-3 each and, with random
// phases, to ~1e-3 of the variance together (the test allows three times that).
TEST(WaveSynthesis, VarianceIsTheBandEnergy) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  const std::vector<WaveComponent> cs = synthesize(j, SynthesisSettings{}, depth, g);
  const FrequencyBand band = default_band(j);
  const double period = 200.0 / (band.f_max - band.f_min);  // s
  const std::size_t n = 8192;
  const std::vector<double> eta = elevation_series(cs, period / static_cast<double>(n), n);
  const double m0 = j.moment(0);
  EXPECT_NEAR(variance(eta), component_energy(cs), 3e-3 * component_energy(cs));
  EXPECT_NEAR(variance(eta), 0.994 * m0, 3.2e-3 * m0);  // plus the midpoint rule's 2e-4
}

TEST(WaveSynthesis, EqualEnergyBinsEachCarryTheirShare) {
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  const FrequencyBand band = default_band(pm);
  const int n = 150;
  const double energy = pm_cumulative(band.f_max) - pm_cumulative(band.f_min);  // m^2
  const std::vector<double> edges = equal_energy_edges(pm, band, n);
  ASSERT_EQ(edges.size(), 151u);
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(pm_cumulative(edges[i + 1]) - pm_cumulative(edges[i]), energy / n, 1e-12 * energy) << i;

  SynthesisSettings s;
  s.count = n;
  s.spacing = FrequencySpacing::equal_energy;
  const std::vector<WaveComponent> cs = synthesize(pm, s, depth, g);
  ASSERT_EQ(cs.size(), 150u);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(0.5 * cs[i].amplitude * cs[i].amplitude, energy / n, 1e-14 * energy);
    // Energy centroid by composite Simpson on the closed-form density.
    const double a = edges[i], b = edges[i + 1];
    const auto density = [](double f) {
      return 5.0 / 16.0 * hs * hs * std::pow(tp, -4) * std::pow(f, -5) * std::exp(-1.25 / std::pow(tp * f, 4));
    };
    const int m = 200;
    double s0 = 0.0, s1 = 0.0;
    for (int k = 0; k <= m; ++k) {
      const double f = a + (b - a) * k / m;
      const double w = (k == 0 || k == m) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      s0 += w * density(f);
      s1 += w * f * density(f);
    }
    const double f_centroid = s1 / s0;
    EXPECT_NEAR(cs[i].omega / (2.0 * pi), f_centroid, 1e-9 * f_centroid) << i;
    EXPECT_GT(cs[i].omega / (2.0 * pi), a);
    EXPECT_LT(cs[i].omega / (2.0 * pi), b);
  }
  EXPECT_NEAR(component_energy(cs), energy, 1e-12 * energy);

  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  const std::vector<double> je = equal_energy_edges(j, default_band(j), 200);
  const double bin = j.moment(0, je.front(), je.back()) / 200.0;
  for (std::size_t i = 0; i + 1 < je.size(); ++i) EXPECT_NEAR(j.moment(0, je[i], je[i + 1]), bin, 1e-11 * bin) << i;
}

// Welch PSD of a 36 h record against the target spectrum, band by band over the energetic part
// (S > S_peak / 10). Each 0.01 Hz band averages B ~ 20 Welch bins of K = 63 segments; for a Gaussian sea
// the relative standard error would be 1.03 / sqrt(K B / 1.5) = 3.6 % (1.5: the Hann window's noise
// bandwidth in bins); the test allows three of those.
TEST(WaveSynthesis, PowerSpectrumMatchesTheTarget) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  for (const FrequencySpacing spacing : {FrequencySpacing::equal_energy, FrequencySpacing::equal}) {
    SynthesisSettings s;
    s.spacing = spacing;
    s.jitter = spacing == FrequencySpacing::equal ? 1.0 : 0.0;  // no 1/df repetition
    s.count = 400;
    s.seed = 7;
    const double dt = 0.5;
    const std::size_t n = std::size_t{1} << 18, segment = 4096;
    const std::vector<WaveComponent> cs = synthesize(j, s, depth, g);
    const std::vector<double> eta = elevation_series_fast(cs, dt, n);
    const std::vector<double> check = elevation_series(cs, dt, 3000);
    for (std::size_t k = 0; k < check.size(); ++k) ASSERT_NEAR(eta[k], check[k], 1e-12 * hs) << k;
    const PowerSpectrum psd = welch_psd(eta, dt, segment);
    ASSERT_EQ(psd.segments, 127u);
    const double df = psd.frequency[1];
    const double s_peak = j.density(j.peak_frequency());
    int bands = 0;
    double worst = 0.0;
    for (double f0 = 0.06; f0 < 0.4; f0 += 0.01) {
      double measured = 0.0, f_lo = 0.0, f_hi = 0.0;
      int bins = 0;
      for (std::size_t k = 1; k < psd.frequency.size(); ++k) {
        if (psd.frequency[k] < f0 || psd.frequency[k] >= f0 + 0.01) continue;
        if (bins++ == 0) f_lo = psd.frequency[k] - 0.5 * df;
        f_hi = psd.frequency[k] + 0.5 * df;
        measured += psd.density[k] * df;
      }
      if (j.density(f0) < 0.1 * s_peak || j.density(f0 + 0.01) < 0.1 * s_peak) continue;
      ++bands;
      const double target = j.moment(0, f_lo, f_hi);
      const double sigma = 1.03 / std::sqrt(static_cast<double>(psd.segments) * bins / 1.5);
      EXPECT_NEAR(measured / target, 1.0, 3.0 * sigma) << "band from " << f0 << " Hz";
      worst = std::max(worst, std::abs(measured / target - 1.0));
    }
    EXPECT_GE(bands, 4);
    RecordProperty(spacing == FrequencySpacing::equal ? "worst_band_error_equal" : "worst_band_error_equal_energy",
                   std::to_string(worst));
  }
}

TEST(WaveSynthesis, SameSeedSameSeaBitForBit) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  SynthesisSettings s;
  s.seed = 42;
  s.jitter = 0.3;
  const std::vector<WaveComponent> a = synthesize(j, s, depth, g), b = synthesize(j, s, depth, g);
  const std::vector<double> ea = elevation_series(a, 0.25, 2000), eb = elevation_series(b, 0.25, 2000);
  for (std::size_t k = 0; k < ea.size(); ++k) ASSERT_EQ(ea[k], eb[k]) << k;
  s.seed = 43;
  const std::vector<double> ec = elevation_series(synthesize(j, s, depth, g), 0.25, 2000);
  double correlation = 0.0;
  for (std::size_t k = 0; k < ea.size(); ++k) correlation += ea[k] * ec[k];
  correlation /= static_cast<double>(ea.size()) * std::sqrt(variance(ea) * variance(ec));
  EXPECT_LT(std::abs(correlation), 0.2);  // different seas (independent ones: ~ 1 / sqrt(record / Tc))
  int equal_phases = 0;
  const std::vector<WaveComponent> c = synthesize(j, s, depth, g);
  for (std::size_t i = 0; i < a.size(); ++i) equal_phases += a[i].phase == c[i].phase;
  EXPECT_EQ(equal_phases, 0);
}

// The phases are the documented function of the standard-specified engine output.
TEST(WaveSynthesis, PhasesFollowTheDocumentedDistribution) {
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(std::numeric_limits<std::uint64_t>::max()), 1.0);
  EXPECT_EQ(unit_interval(std::uint64_t{1} << 63), 0.5);
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  SynthesisSettings s;
  s.count = 10000;
  s.seed = 5489;  // std::mt19937_64::default_seed
  const std::vector<WaveComponent> cs = synthesize(pm, s, depth, g);
  EXPECT_EQ(cs[9999].phase, 2.0 * pi * unit_interval(9981545732273789042ULL));
  EXPECT_LT(2.0 * pi * unit_interval(std::numeric_limits<std::uint64_t>::max()), 2.0 * pi);
}

TEST(WaveSynthesis, JitterStaysInItsBinAndLeavesThePhases) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  SynthesisSettings s;
  const std::vector<WaveComponent> plain = synthesize(j, s, depth, g);
  s.jitter = 1.0;
  const std::vector<WaveComponent> jittered = synthesize(j, s, depth, g);
  const FrequencyBand band = default_band(j);
  const double df = (band.f_max - band.f_min) / 200.0;
  int moved = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].phase, jittered[i].phase);
    const double f = jittered[i].omega / (2.0 * pi);
    EXPECT_GE(f, band.f_min + static_cast<double>(i) * df);
    EXPECT_LE(f, band.f_min + static_cast<double>(i + 1) * df);
    EXPECT_NEAR(jittered[i].amplitude, std::sqrt(2.0 * j.density(f) * df), 1e-15);
    moved += std::abs(f - plain[i].omega / (2.0 * pi)) > 0.01 * df;
  }
  EXPECT_GT(moved, 190);
}

TEST(WaveSynthesis, RejectsBadSettings) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  SynthesisSettings s;
  s.count = 0;
  EXPECT_THROW(synthesize(j, s, depth, g), std::invalid_argument);
  s = SynthesisSettings{};
  s.jitter = 1.5;
  EXPECT_THROW(synthesize(j, s, depth, g), std::invalid_argument);
  s = SynthesisSettings{};
  s.f_min = 0.3;
  s.f_max = 0.2;
  EXPECT_THROW(synthesize(j, s, depth, g), std::invalid_argument);
  const WaveSpectrum t = WaveSpectrum::table({0.1, 0.2}, {1.0, 1.0});
  s = SynthesisSettings{};
  s.f_min = 0.3;
  s.f_max = 0.4;
  EXPECT_THROW(synthesize(t, s, depth, g), std::invalid_argument);
}

// ---- FFT and Welch -------------------------------------------------------------------------------------

TEST(Fft, AgreesWithTheDefiningSum) {
  std::mt19937_64 engine(3);
  for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 12u, 17u, 64u, 100u, 97u, 1000u}) {
    std::vector<std::complex<double>> x(n);
    double norm = 0.0;
    for (auto& v : x) {
      v = {unit_interval(engine()) - 0.5, unit_interval(engine()) - 0.5};
      norm += std::norm(v);
    }
    const auto fast = dft(x), slow = dft_direct(x);
    const auto back = dft(fast, true);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_LT(std::abs(fast[k] - slow[k]), 1e-13 * std::sqrt(norm)) << "n = " << n << ", k = " << k;
      EXPECT_LT(std::abs(back[k] / static_cast<double>(n) - x[k]), 1e-14 * std::sqrt(norm)) << n;
    }
  }
  // A pure exponential e^{2 pi i 3 n / N} transforms to N at k = 3.
  const std::size_t n = 30;
  std::vector<std::complex<double>> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = std::polar(1.0, 2.0 * pi * 3.0 * static_cast<double>(j) / n);
  const auto X = dft(x);
  for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(std::abs(X[k]), k == 3 ? 30.0 : 0.0, 1e-12);
  std::vector<std::complex<double>> odd(6);
  EXPECT_THROW(fft_radix2(odd), std::invalid_argument);
}

// Hann window, sinusoid on a bin: its power sits in bins k-1..k+1 and sums to A^2 / 2 exactly.
TEST(WelchPsd, SinusoidCarriesItsVariance) {
  const double dt = 0.1, amplitude = 1.7;
  const std::size_t l = 256;
  const double f = 12.0 / (l * dt);
  std::vector<double> x(4096);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = amplitude * std::cos(2.0 * pi * f * k * dt + 0.4);
  const PowerSpectrum p = welch_psd(x, dt, l);
  EXPECT_EQ(p.segments, 31u);
  const double df = 1.0 / (l * dt);
  EXPECT_NEAR(p.frequency[12], f, 1e-12);
  EXPECT_NEAR((p.density[11] + p.density[12] + p.density[13]) * df, 0.5 * amplitude * amplitude, 1e-12);
  for (std::size_t k = 0; k < p.density.size(); ++k)
    if (k < 11 || k > 13) {
      EXPECT_LT(p.density[k] * df, 1e-20) << k;
    }
}

// White noise of variance s^2 has the flat one-sided density 2 s^2 dt.
TEST(WelchPsd, WhiteNoiseLevel) {
  std::mt19937_64 engine(11);
  const double dt = 0.05;
  std::vector<double> x(1 << 16);
  for (double& v : x) v = unit_interval(engine()) - 0.5;  // variance 1/12
  const std::size_t l = 512;
  const PowerSpectrum p = welch_psd(x, dt, l);
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < p.density.size(); ++k) mean += p.density[k];
  mean /= static_cast<double>(p.density.size() - 2);
  const double level = 2.0 * dt / 12.0;
  const double sigma = 1.03 / std::sqrt(static_cast<double>(p.segments) * (p.density.size() - 2) / 1.5);
  EXPECT_NEAR(mean / level, 1.0, 4.0 * sigma);
  EXPECT_THROW(welch_psd(x, 0.0, l), std::invalid_argument);
  EXPECT_THROW(welch_psd(std::vector<double>(10), dt, l), std::invalid_argument);
}

// ---- elevation records -----------------------------------------------------------------------------------

namespace {

// A record of the sea `cs` at the origin, N samples from t0 at dt.
void make_record(const std::vector<WaveComponent>& cs, double t0, double dt, std::size_t n, std::vector<double>& t,
                 std::vector<double>& eta) {
  const WaveField field(settings(), cs);
  t.resize(n);
  eta.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = t0 + static_cast<double>(k) * dt;
    eta[k] = field.elevation(0.0, 0.0, t[k]) + 0.3;  // plus a mean level
  }
}

}  // namespace

TEST(ElevationRecord, RoundTripReproducesTheSamples) {
  SynthesisSettings s;
  s.count = 40;
  s.jitter = 0.5;
  const std::vector<WaveComponent> sea = synthesize(WaveSpectrum::jonswap(hs, tp, 3.3), s, depth, g);
  for (std::size_t n : {1000u, 1024u, 999u}) {
    std::vector<double> t, eta;
    make_record(sea, 12.5, 0.4, n, t, eta);
    double mean = 0.0, peak = 0.0;
    for (double e : eta) mean += e;
    mean /= static_cast<double>(n);
    for (double e : eta) peak = std::max(peak, std::abs(e - mean));
    const std::vector<WaveComponent> cs = components_from_record(t, eta, depth, g, 0.7, 0.0);
    EXPECT_EQ(cs.size(), n / 2);
    const WaveField field(settings(), cs);
    const double period = static_cast<double>(n) * 0.4;
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(field.elevation(0.0, 0.0, t[k]), eta[k] - mean, 1e-12 * peak) << "n = " << n << ", k = " << k;
      EXPECT_NEAR(field.elevation(0.0, 0.0, t[k] + period), eta[k] - mean, 1e-12 * peak) << "periodic, k = " << k;
    }
    for (const WaveComponent& c : cs) {
      EXPECT_EQ(c.heading, 0.7);
      EXPECT_NEAR(g * c.wave_number * std::tanh(c.wave_number * depth), c.omega * c.omega, 1e-13 * c.omega * c.omega);
    }
  }
}

TEST(ElevationRecord, BinFrequencyWavesAreRecoveredAndFiltered) {
  const std::size_t n = 600;
  const double dt = 0.25, period = n * dt;
  const double f1 = 5.0 / period, f2 = 40.0 / period;
  const std::vector<WaveComponent> sea = {{0.8, 2.0 * pi * f1, 0.0, 1.1, 0.0}, {0.2, 2.0 * pi * f2, 0.0, 4.0, 0.0}};
  std::vector<double> t, eta;
  make_record(sea, 3.0, dt, n, t, eta);
  const std::vector<WaveComponent> all = components_from_record(t, eta, depth, g, 0.0, 0.0);
  EXPECT_NEAR(all[4].amplitude, 0.8, 1e-13);
  EXPECT_NEAR(all[4].phase, 1.1, 1e-12);
  EXPECT_NEAR(all[39].amplitude, 0.2, 1e-13);
  EXPECT_NEAR(all[39].phase, 4.0, 1e-12);
  EXPECT_NEAR(all[4].omega, 2.0 * pi * f1, 1e-15);
  for (std::size_t j = 0; j < all.size(); ++j)
    if (j != 4 && j != 39) {
      EXPECT_LT(all[j].amplitude, 1e-13) << j;
    }
  // f_max between the two: only the first wave is left.
  const std::vector<WaveComponent> low = components_from_record(t, eta, depth, g, 0.0, 0.5 * (f1 + f2));
  EXPECT_EQ(low.size(), 22u);
  const WaveField field(settings(), low);
  for (std::size_t k = 0; k < n; k += 7)
    EXPECT_NEAR(field.elevation(0.0, 0.0, t[k]), 0.8 * std::cos(-2.0 * pi * f1 * t[k] + 1.1), 1e-12);
}

TEST(ElevationRecord, NyquistTerm) {
  std::vector<double> t(8), eta(8);
  for (std::size_t k = 0; k < 8; ++k) {
    t[k] = 0.5 * k;
    eta[k] = k % 2 ? -0.3 : 0.3;
  }
  const std::vector<WaveComponent> cs = components_from_record(t, eta, depth, g, 0.0, 0.0);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_NEAR(cs[3].amplitude, 0.3, 1e-15);
  EXPECT_NEAR(cs[3].omega, pi / 0.5, 1e-14);
  const WaveField field(settings(), cs);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_NEAR(field.elevation(0.0, 0.0, t[k]), eta[k], 1e-14);
}

TEST(ElevationRecord, RejectsNonUniformRecords) {
  std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4}, eta = {0.0, 0.1, 0.0, -0.1, 0.0};
  EXPECT_EQ(first_nonuniform_sample(t), 5u);
  t[2] = 0.2 + 0.5e-5;  // within 1e-4 dt
  EXPECT_EQ(first_nonuniform_sample(t), 5u);
  t[2] = 0.21;
  EXPECT_EQ(first_nonuniform_sample(t), 2u);
  EXPECT_THROW(components_from_record(t, eta, depth, g, 0.0, 0.0), std::invalid_argument);
  t = {0.0, 0.2, 0.1, 0.3, 0.4};
  EXPECT_EQ(first_nonuniform_sample(t), 1u);
  t = {0.4, 0.3, 0.2, 0.1, 0.0};
  EXPECT_EQ(first_nonuniform_sample(t), 1u);
  t = {0.0, 0.1, 0.2, 0.3, 0.4};
  EXPECT_THROW(components_from_record(t, {0.0, 1.0}, depth, g, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(components_from_record({0.0}, {0.0}, depth, g, 0.0, 0.0), std::invalid_argument);
  eta[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(components_from_record(t, eta, depth, g, 0.0, 0.0), std::invalid_argument);
}

}  // namespace floatdyn
