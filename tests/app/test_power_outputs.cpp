// simulation.output.power against a conservation law: in a free heave decay of OC4 (still water), at two
// successive upward peaks the platform is at rest, so the mechanical energy lost over the cycle is the drop of
// the heave potential (1/2) K33 A^2 (K33 from `check`: hydrostatics and the mooring's linearised stiffness), and
// the power channels integrated over the cycle must equal it: Morison drag (the heave plates), a linear
// radiation damper and Rayleigh damping, each on. The radiation channel is also -B33 z'^2 of the recorded
// velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/io/hdf5_file.hpp"
#include "src/io/model_reader.hpp"
#include "src/system/model_check.hpp"
#include "src/system/simulation.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi.yaml";

// Runs the model into a file of that name in the temporary directory; returns its path.
std::string run_to_file(const ModelDescription& model, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  RunOptions options;
  options.output_path = path;
  run_simulation(model, options);
  return path;
}

TEST(PowerOutputs, HeaveDecayWorkEqualsTheLossOfPotentialEnergyPerCycle) {
  const double b33 = 2.0e5;  // kg/s
  YamlReader reader = YamlReader::from_file(oc4);
  for (const std::string& s :
       {std::string("simulation.initial.offset=[0, 0, 1, 0, 0, 0]"), std::string("simulation.output.power=true"),
        std::string("simulation.duration=110"), std::string("simulation.output_dt=0.05"),
        "hydro.radiation_damping.heave=" + std::to_string(b33),
        std::string("hydro.rayleigh_damping.modes=[{period: 17.3, ratio: 0.01}, {period: 26.8, ratio: 0.01}]")})
    reader.set(s);
  const ModelDescription model = read_model(reader);
  const ModelCheck check = check_model(model);
  const double k33 = check.total_stiffness(2, 2);
  const double z_eq = check.equilibrium[2];

  const std::string path = run_to_file(model, "floatdyn_power_outputs.h5");
  std::vector<unsigned long long> dims;
  const std::vector<double> t = read_dataset(path, "time", &dims);
  const std::vector<double> q = read_dataset(path, "platform/position", &dims);
  const std::vector<double> v = read_dataset(path, "platform/velocity", &dims);
  const std::vector<double> p = read_dataset(path, "platform/power", &dims);
  ASSERT_EQ(dims.size(), 2u);
  ASSERT_EQ(dims[1], 3u);
  const size_t n = t.size();
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) y[i] = q[6 * i + 2] - z_eq;
  for (size_t i = 0; i < n; ++i)
    ASSERT_NEAR(p[3 * i + 1], -b33 * v[6 * i + 2] * v[6 * i + 2], 1e-9 * b33 * 1.0);

  std::vector<size_t> peaks;
  for (size_t i = 1; i + 1 < n; ++i)
    if (y[i] > 0.0 && y[i] > y[i - 1] && y[i] >= y[i + 1]) peaks.push_back(i);
  ASSERT_GE(peaks.size(), 4u);
  for (size_t k = 0; k + 1 < peaks.size(); ++k) {
    double work = 0.0, by_source[3] = {0.0, 0.0, 0.0};
    for (size_t i = peaks[k]; i < peaks[k + 1]; ++i)
      for (int s = 0; s < 3; ++s) {
        const double w = 0.5 * (p[3 * i + s] + p[3 * (i + 1) + s]) * (t[i + 1] - t[i]);  // trapezoid
        work += w;
        by_source[s] += w;
      }
    const double loss = 0.5 * k33 * (y[peaks[k + 1]] * y[peaks[k + 1]] - y[peaks[k]] * y[peaks[k]]);
    std::printf("[ power    ] cycle %zu: A %.3f -> %.3f m, work / loss %.5f; drag %.3f, radiation %.3f, Rayleigh %.3f\n",
                k, y[peaks[k]], y[peaks[k + 1]], work / loss, by_source[0] / work, by_source[1] / work,
                by_source[2] / work);
    EXPECT_NEAR(work / loss, 1.0, 2e-3) << "cycle " << k;
    for (int s = 0; s < 3; ++s) EXPECT_LT(by_source[s], 0.0) << "cycle " << k << " source " << s;
  }
  // The file's work/ scalars are the channels integrated over the whole run (the same trapezoid).
  const char* names[3] = {"work/platform_drag", "work/radiation", "work/linear_damping"};
  for (int s = 0; s < 3; ++s) {
    double integral = 0.0;
    for (size_t i = 0; i + 1 < n; ++i) integral += 0.5 * (p[3 * i + s] + p[3 * (i + 1) + s]) * (t[i + 1] - t[i]);
    EXPECT_NEAR(read_dataset(path, names[s], &dims)[0], integral, 1e-9 * std::abs(integral)) << names[s];
  }
  std::filesystem::remove(path);
}

// With dynamic lines (MoorDyn's 80 % of critical axial damping): the power by the body on each line at its
// fairlead, summed over the lines, is the negative of the mooring's generalised force times the platform's
// generalised velocity (platform/force/mooring, formed the other way, through the body's map), and the axial
// damping only ever takes energy out.
TEST(PowerOutputs, DynamicLinesFairleadPowerIsTheMooringForceTimesTheVelocity) {
  YamlReader reader = YamlReader::from_file(oc4);
  for (const std::string s :
       {"mooring.model=dynamic", "mooring.line_types[0].axial_damping=-0.8", "simulation.initial.offset=[8, 0, 1, 0, 0, 0]",
        "simulation.output.power=true", "simulation.output.force_components=true", "simulation.duration=20",
        "simulation.output_dt=0.1"})
    reader.set(s);
  const ModelDescription model = read_model(reader);
  const std::string path = run_to_file(model, "floatdyn_power_lines.h5");
  std::vector<unsigned long long> dims;
  const std::vector<double> v = read_dataset(path, "platform/velocity", &dims);
  const std::vector<double> f = read_dataset(path, "platform/force/mooring", &dims);
  const size_t n = v.size() / 6;
  std::vector<double> fairlead(n, 0.0);
  int lines = 0;
  double axial = 0.0;
  for (const std::string& line : group_members(path, "mooring")) {
    const std::vector<double> p = read_dataset(path, "mooring/" + line + "/power", &dims);
    ASSERT_EQ(dims[1], 4u);
    for (size_t i = 0; i < n; ++i) {
      fairlead[i] += p[4 * i];
      EXPECT_LE(p[4 * i + 2], 1e-9) << line << " row " << i;
      axial += p[4 * i + 2];
    }
    ++lines;
  }
  EXPECT_EQ(lines, 3);
  EXPECT_LT(axial, 0.0);
  double largest = 0.0, difference = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double qv = 0.0;
    for (int d = 0; d < 6; ++d) qv += f[6 * i + d] * v[6 * i + d];
    largest = std::max(largest, std::abs(qv));
    difference = std::max(difference, std::abs(fairlead[i] + qv));
  }
  EXPECT_GT(largest, 1e3);  // W: the lines work on the platform
  EXPECT_LT(difference, 1e-9 * largest);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace floatdyn
