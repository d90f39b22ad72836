// Wave descriptions in the model file reach the built sea state: a regular wave, a synthesised JONSWAP sea
// (energy against Hs^2/16) and an elevation record (reproduced at its samples).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "src/io/model_reader.hpp"
#include "src/system/model_builder.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";

ModelDescription with_waves(const std::string& waves) {
  YamlReader reader = YamlReader::from_file(oc4);
  reader.set("environment.waves=" + waves);
  return read_model(reader);
}

TEST(ModelWaves, RegularWaveHeightAndPeriod) {
  const BuiltModel m = build_model(with_waves("{type: regular, height: 3, period: 14.1}"));
  ASSERT_EQ(m.sea->waves.components().size(), 1u);
  EXPECT_DOUBLE_EQ(m.sea->waves.components()[0].amplitude, 1.5);
  EXPECT_NEAR(m.sea->waves.components()[0].omega, 2 * std::numbers::pi / 14.1, 1e-12);
  EXPECT_NEAR(m.sea->elevation(0.0, 0.0, 0.0), 1.5, 1e-12);
}

TEST(ModelWaves, JonswapSeaCarriesTheSpectrumsEnergy) {
  const BuiltModel m =
      build_model(with_waves("{type: irregular, spectrum: jonswap, hs: 6, tp: 10, gamma: 3.3, components: 300, seed: 3}"));
  const auto& c = m.sea->waves.components();
  ASSERT_EQ(c.size(), 300u);
  double variance = 0.0;
  for (const WaveComponent& w : c) variance += w.amplitude * w.amplitude / 2;
  // m0 = Hs^2 / 16 over the whole spectrum; the synthesis band holds nearly all of it.
  EXPECT_NEAR(variance / (36.0 / 16.0), 1.0, 1e-2);
  // The statics of the same model are in still water.
  EXPECT_TRUE(build_model(with_waves("{type: irregular, hs: 6, tp: 10}"), SeaCondition::still_water).sea->waves.still());
}

TEST(ModelWaves, ElevationRecordIsReproducedAtItsSamples) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "floatdyn-record-test";
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "record.txt");
  out.precision(17);
  out << "# t eta\n";
  std::vector<double> t, eta;
  for (int k = 0; k < 256; ++k) {
    t.push_back(0.5 * k);
    eta.push_back(0.8 * std::sin(0.21 * k) + 0.3 * std::cos(0.05 * k * k / 40.0));
    out << t.back() << " " << eta.back() << "\n";
  }
  out.close();
  const BuiltModel m = build_model(with_waves("{type: record, file: " + (dir / "record.txt").string() + "}"));
  // The record's mean is a water level, not a wave: the field reproduces eta - mean.
  double mean = 0.0;
  for (double e : eta) mean += e / static_cast<double>(eta.size());
  for (size_t k = 0; k < t.size(); k += 17) EXPECT_NEAR(m.sea->elevation(0.0, 0.0, t[k]), eta[k] - mean, 1e-9);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace floatdyn
