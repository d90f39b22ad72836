// Paper case 4 (Fig. 10): the pitch resonance (0.26 Hz) in the tank's irregular sea. The paper's measured and
// CAsT pitch PSDs peak there as well as at the wave peak (0.75 Hz), "excited by low wave frequency components".
// Reduced runs of the paper's deck (quasi-static lines, 140 s, 100 components; docs/validation.md has the paper's
// model in full): the JONSWAP of Tp 1.34 s has no energy at 0.26 Hz, yet the pitch resonance responds, and more
// than in proportion to the wave height (a linear response would halve with Hs, a second-order one quarter);
// the assumed low-frequency band of case4-low-frequency.yaml carries the energy its table says and raises the
// resonance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/waves/wave_spectrum.hpp"
#include "models/waves/welch_psd.hpp"
#include "src/analysis/spectral_summary.hpp"
#include "src/io/model_reader.hpp"
#include "src/io/numeric_table.hpp"
#include "src/io/yaml_reader.hpp"
#include "src/system/model_check.hpp"
#include "src/system/simulation.hpp"

namespace floatdyn {
namespace {

const std::string cases = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/";
constexpr double band_low = 0.15, band_high = 0.40;  // Hz, below the wave band, about the pitch mode

struct Case4Run {
  PowerSpectrum wave, pitch;
  double pitch_mode_frequency = 0.0;  // Hz, the coupled pitch mode of `check`
};

Case4Run run_case4(const std::string& deck, const std::string& extra = "") {
  YamlReader reader = YamlReader::from_file(cases + deck);
  reader.set("mooring.model=quasi-static");
  reader.set("simulation.duration=140");
  reader.set("environment.waves.components=100");
  if (!extra.empty()) reader.set(extra);
  const ModelDescription model = read_model(reader);
  RunOptions options;
  options.keep_series = true;
  const RunSummary run = run_simulation(model, options);
  const RunSeries& s = run.series;
  std::vector<double> eta, pitch;
  for (size_t k = 0; k < s.time.size(); ++k)
    if (s.time[k] >= 20.0) eta.push_back(s.elevation[k]), pitch.push_back(s.position[k][4]);
  const double dt = s.time[1] - s.time[0];
  const size_t segment = static_cast<size_t>(std::lround(40.0 / dt));
  Case4Run out{welch_psd(eta, dt, segment), welch_psd(pitch, dt, segment), 0.0};
  out.pitch_mode_frequency = 1.0 / check_model(model).coupled_modes[4].period;
  return out;
}

// The deck as it is (reduced as above), shared by both tests.
const Case4Run& jonswap_run() {
  static const Case4Run run = run_case4("case4-jonswap.yaml");
  return run;
}

TEST(PaperCase4, PitchResonanceRespondsNonlinearlyInTheJonswapSea) {
  const Case4Run& full = jonswap_run();
  const Case4Run half = run_case4("case4-jonswap.yaml", "environment.waves.hs=0.03");
  const SpectralSummary wave = summarise(full.wave), wave_band = summarise(full.wave, band_low, band_high);
  // No wave energy about the pitch mode: the band's density is below 1e-4 of the peak's (rounding and the
  // window's leakage; the spectrum's own is S_J(0.26 Hz) / S_J(fp) ~ 1e-37).
  EXPECT_LT(wave_band.peak_density, 1e-4 * wave.peak_density);
  // Yet pitch peaks at its mode in that band, ...
  const SpectralSummary pitch_band = summarise(full.pitch, band_low, band_high);
  EXPECT_NEAR(pitch_band.peak_frequency / full.pitch_mode_frequency, 1.0, 0.05)
      << pitch_band.peak_frequency << " Hz against the mode's " << full.pitch_mode_frequency;
  // ... and that response falls more than in proportion to the wave height (observed 3.4x for Hs halved),
  // while the whole pitch response, wave-frequency dominated, halves as a linear one does.
  const double slow = std::sqrt(pitch_band.m0 / summarise(half.pitch, band_low, band_high).m0);
  const double whole = std::sqrt(summarise(full.pitch).m0 / summarise(half.pitch).m0);
  EXPECT_GT(slow, 2.6) << "pitch band std dev ratio for Hs 0.06 / 0.03";
  EXPECT_NEAR(whole, 2.0, 0.2) << "pitch std dev ratio for Hs 0.06 / 0.03";
}

TEST(PaperCase4, AssumedLowFrequencyBandRaisesThePitchResonance) {
  std::vector<double> f, S;
  for (const NumericRow& row : read_numeric_rows(cases + "case4-low-frequency.spectrum", "f S"))
    f.push_back(row.values[0]), S.push_back(row.values[1]);
  const double table_band = WaveSpectrum::table(f, S).moment(0, band_low, band_high);  // m^2
  const Case4Run& plain = jonswap_run();
  const Case4Run banded = run_case4("case4-low-frequency.yaml");
  // The run's sea carries the table's band (synthesis and Welch estimate against the table's integral).
  EXPECT_NEAR(std::sqrt(summarise(banded.wave, band_low, band_high).m0 / table_band), 1.0, 0.05);
  const SpectralSummary with = summarise(banded.pitch, band_low, band_high);
  const SpectralSummary without = summarise(plain.pitch, band_low, band_high);
  EXPECT_NEAR(with.peak_frequency / banded.pitch_mode_frequency, 1.0, 0.05);
  EXPECT_GT(std::sqrt(with.m0 / without.m0), 1.3) << "pitch band std dev, with the band over without";
  // The wave band itself is the same sea: its variance within 2 %.
  EXPECT_NEAR(summarise(banded.wave, 0.5, 2.0).m0 / summarise(plain.wave, 0.5, 2.0).m0, 1.0, 0.02);
}

}  // namespace
}  // namespace floatdyn
