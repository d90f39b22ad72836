// The floatdyn executable end to end: statics and catenary outputs against MODEL §7, a run's HDF5 file,
// a killed run's file, and every class of bad input (message naming file and key, exit status 2, no file).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "src/io/hdf5_file.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string binary = FLOATDYN_BINARY;
const std::string cases = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/";

struct Result {
  int status;
  std::string out;
  std::string err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "floatdyn-cli-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  Result run(const std::string& arguments) const {
    const std::string command =
        binary + " " + arguments + " >" + (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ / "stdout"), slurp(dir_ / "stderr")};
  }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  fs::path dir_;
};

double json_number(const std::string& json, const std::string& key, int occurrence = 0) {
  const std::regex pattern("\"" + key + "\":(-?[0-9.eE+-]+)");
  auto it = std::sregex_iterator(json.begin(), json.end(), pattern);
  for (int i = 0; i < occurrence && it != std::sregex_iterator(); ++i) ++it;
  if (it == std::sregex_iterator()) throw std::runtime_error("no key " + key + " in " + json);
  return std::stod((*it)[1]);
}

TEST_F(Cli, CatenaryMatchesTheOc4ReferenceLine) {
  // MODEL §7: span 796.732 m, height 186 m, L 835.5 m, EA 7.536e8 N, w from 113.35 kg/m in seawater.
  const double w = (113.35 - 1025.0 * std::numbers::pi * 0.0766 * 0.0766 / 4.0) * 9.80665;
  const Result r = run("catenary --span 796.732 --height 186 --length 835.5 --ea 7.536e8 --weight " +
                       std::to_string(w) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, "fairlead_h") / 900.6e3, 1.0, 2e-3);
  EXPECT_NEAR(json_number(r.out, "fairlead_v") / 628.9e3, 1.0, 2e-3);
  EXPECT_NEAR(json_number(r.out, "seabed_length") / 245.1, 1.0, 2e-3);
  EXPECT_NEAR(json_number(r.out, "anchor_v"), 0.0, 1e-6);
}

TEST_F(Cli, StaticsJson) {
  const Result r = run("statics " + cases + "oc4-semi.yaml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(json_number(r.out, "fairlead_tension", i) / 1.0985e6, 1.0, 5e-3);
    EXPECT_NEAR(json_number(r.out, "seabed_length", i) / 245.1, 1.0, 1e-2);
  }
  EXPECT_NE(r.out.find("\"offset\":["), std::string::npos);
}

// --mooring dynamic is mooring.model=dynamic: the OC4 statics with 20-element lines agree with the catenary
// (the quasi-static default) to 0.5 %, and give the dynamic model's node count away in the contact output;
// a value that is not a mooring model is a usage error naming the option.
TEST_F(Cli, MooringAndIntegratorShortcuts) {
  const Result qs = run("statics " + cases + "oc4-semi.yaml --json");
  const Result dyn = run("statics " + cases + "oc4-semi.yaml --mooring dynamic --json");
  ASSERT_EQ(dyn.status, 0) << dyn.err;
  EXPECT_NE(json_number(dyn.out, "fairlead_tension", 0), json_number(qs.out, "fairlead_tension", 0));
  EXPECT_NEAR(json_number(dyn.out, "fairlead_tension", 0) / json_number(qs.out, "fairlead_tension", 0), 1.0, 5e-3);
  const Result human = run("statics " + cases + "oc4-semi.yaml --mooring dynamic");
  EXPECT_NE(human.out.find("(dynamic mooring"), std::string::npos) << human.out;
  const Result bad = run("statics " + cases + "oc4-semi.yaml --mooring elastic");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--mooring"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("quasi-static, dynamic"), std::string::npos) << bad.err;
  const Result badi = run("statics " + cases + "oc4-semi.yaml --integrator euler");
  EXPECT_EQ(badi.status, 2);
  EXPECT_NE(badi.err.find("--integrator"), std::string::npos) << badi.err;
}

// MODEL §6 linear hydrostatic and mooring stiffness of OC4 [Robertson et al. 2014] from `check --json`.
TEST_F(Cli, CheckReportsTheOc4Stiffness) {
  const Result r = run("check " + cases + "oc4-semi.yaml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto diagonal = [&](const std::string& key, int i) {
    const size_t at = r.out.find("\"" + key + "\":[");
    EXPECT_NE(at, std::string::npos) << key;
    std::stringstream values(r.out.substr(at + key.size() + 4));
    double x = 0.0;
    char comma = 0;
    for (int k = 0; k <= i; ++k) values >> x >> comma;
    return x;
  };
  EXPECT_NEAR(json_number(r.out, "displaced_volume") / 13917.0, 1.0, 5e-3);
  EXPECT_NEAR(diagonal("hydrostatic_stiffness_diagonal", 2) / 3.836e6, 1.0, 2e-2);
  EXPECT_NEAR(diagonal("hydrostatic_stiffness_diagonal", 3) / -3.776e8, 1.0, 2e-2);
  EXPECT_NEAR(diagonal("hydrostatic_stiffness_diagonal", 4) / -3.776e8, 1.0, 2e-2);
  EXPECT_NEAR(diagonal("mooring_stiffness_diagonal", 3) / 8.73e7, 1.0, 3e-2);
  EXPECT_NEAR(diagonal("mooring_stiffness_diagonal", 4) / 8.73e7, 1.0, 3e-2);
}

TEST_F(Cli, RunWritesASelfDescribingFile) {
  const fs::path out = dir_ / "run.h5";
  const Result r = run("run " + cases + "oc4-semi-regular.yaml -o " + out.string() +
                       " --set simulation.duration=20 --set simulation.output_dt=0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("surge"), std::string::npos);
  EXPECT_NE(r.out.find("Newton iterations"), std::string::npos);
  std::vector<hsize_t> dims;
  const std::vector<double> time = read_dataset(out.string(), "time", &dims);
  ASSERT_EQ(time.size(), 41u);
  EXPECT_DOUBLE_EQ(time.back(), 20.0);
  read_dataset(out.string(), "platform/position", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{41, 6}));
  read_dataset(out.string(), "platform/velocity", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{41, 6}));
  EXPECT_EQ(read_dataset(out.string(), "waves/elevation").size(), 41u);
  for (const char* line : {"line1", "line2", "line3"}) {
    const std::vector<double> tension = read_dataset(out.string(), std::string("mooring/") + line + "/fairlead_tension");
    ASSERT_EQ(tension.size(), 41u);
    EXPECT_NEAR(tension.front() / 1.0985e6, 1.0, 5e-3);
  }
  EXPECT_GT(read_dataset(out.string(), "solver/steps").at(0), 0.0);
  EXPECT_EQ(read_string_attribute(out.string(), "/", "status"), "complete");
  EXPECT_EQ(read_string_attribute(out.string(), "time", "units"), "s");
  EXPECT_EQ(read_string_attribute(out.string(), "platform/position", "units"), "m, m, m, rad, rad, rad");
  EXPECT_NE(read_string_attribute(out.string(), "/", "command_line").find("--set simulation.duration=20"),
            std::string::npos);
  EXPECT_FALSE(read_string_attribute(out.string(), "/", "floatdyn_version").empty());
  // The stored model is the effective one (with the --set values and the extended base), so it can be rerun.
  const std::string model = read_string_attribute(out.string(), "/", "model");
  EXPECT_NE(model.find("duration: 20"), std::string::npos);
  EXPECT_NE(model.find("main_column"), std::string::npos);
}

// The spectrum of a regular-wave run: the wave's variance (H/2)^2 / 2 and its peak at the wave period.
TEST_F(Cli, SpectrumOfARegularWaveRun) {
  const fs::path out = dir_ / "regular.h5";
  ASSERT_EQ(run("run " + cases + "oc4-semi-regular.yaml -o " + out.string() +
                " --quiet --set simulation.duration=282 --set simulation.output_dt=0.5 --set simulation.dt=0.1")
                .status,
            0);
  const Result r = run("spectrum " + out.string() + " --from 40 --segment 120 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const size_t wave = r.out.find("\"wave_elevation\"");
  ASSERT_NE(wave, std::string::npos);
  const std::string part = r.out.substr(wave);
  EXPECT_NEAR(json_number(part, "m0") / (1.5 * 1.5 / 2), 1.0, 3e-2);
  EXPECT_NEAR(json_number(part, "peak_period") / 14.1, 1.0, 3e-2);
  EXPECT_NE(r.out.find("\"line1_tension\""), std::string::npos);
}

TEST_F(Cli, AKilledRunLeavesAReadableFile) {
  const fs::path out = dir_ / "killed.h5";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string model = cases + "oc4-semi-regular.yaml";
    const std::string file = out.string();
    execl(binary.c_str(), binary.c_str(), "run", model.c_str(), "-o", file.c_str(), "--quiet", "--set",
          "simulation.duration=3000", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until some rows have been flushed, then kill the run without warning.
  size_t rows = 0;
  for (int i = 0; i < 600 && rows < 100; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      rows = read_dataset(out.string(), "time").size();
    } catch (const std::exception&) {
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(rows, 100u) << "the run did not flush rows in time";
  const std::vector<double> time = read_dataset(out.string(), "time");
  std::vector<hsize_t> dims;
  const std::vector<double> position = read_dataset(out.string(), "platform/position", &dims);
  EXPECT_GE(time.size(), rows);
  EXPECT_GE(dims.at(0), rows);
  for (size_t i = 1; i < time.size(); ++i) ASSERT_NEAR(time[i] - time[i - 1], 0.25, 1e-9);
  for (double x : position) ASSERT_TRUE(std::isfinite(x));
  EXPECT_EQ(read_string_attribute(out.string(), "/", "status"), "running");
}

struct BadInput {
  const char* name;
  const char* replace;   // text in oc4-semi.yaml ...
  const char* with;      // ... replaced by this
  const char* key_path;  // expected in the message
  const char* expected;  // expected in the message
};

class BadInputs : public Cli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(BadInputs, OneLineNamingFileAndKeyExitStatus2AndNoFile) {
  const BadInput c = GetParam();
  std::string text = slurp(cases + "oc4-semi.yaml");
  const size_t at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos) << c.replace;
  text.replace(at, std::string(c.replace).size(), c.with);
  const fs::path model = write("model.yaml", text);
  const fs::path out = dir_ / "out.h5";
  for (const std::string& command : {"run " + model.string() + " -o " + out.string(), "statics " + model.string()}) {
    const Result r = run(command);
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(model.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.key_path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Classes, BadInputs,
    ::testing::Values(
        BadInput{"missing key", "  depth: 200", "  # no depth", "environment.depth", "expected"},
        BadInput{"misspelt key", "  rho: 1025", "  rhoo: 1025", "environment.rhoo", "did you mean \"rho\""},
        BadInput{"wrong type", "depth: 200", "depth: deep", "environment.depth", "expected"},
        BadInput{"negative diameter", "d: 6.5", "d: -6.5", "platform.members[0].d", "positive"},
        BadInput{"zero depth", "depth: 200", "depth: 0", "environment.depth", "positive"},
        BadInput{"negative mass", "mass: 249718", "mass: -249718", "turbine.rigid_masses[0].mass", "positive"},
        BadInput{"zero length", "length: 835.5, anchor: anchor1", "length: 0, anchor: anchor1",
                 "mooring.lines[0].length", "positive"},
        BadInput{"line too long", "length: 835.5, anchor: anchor1", "length: 1500, anchor: anchor1",
                 "mooring.lines[0].length", "equilibrium"},
        BadInput{"line too short", "length: 835.5, anchor: anchor1", "length: 600, anchor: anchor1",
                 "mooring.lines[0].length", "equilibrium"},
        BadInput{"member above the surface", "rA: [0, 0, -20]", "rA: [0, 0, 1]", "platform.members[0]",
                 "above the still water level"},
        BadInput{"unknown reference", "anchor: anchor1,", "anchor: anchor9,", "mooring.lines[0].anchor",
                 "unknown point \"anchor9\""},
        BadInput{"jacobian max age zero", "max_newton_iterations: 25",
                 "max_newton_iterations: 25\n    jacobian_max_age: 0", "simulation.newmark.jacobian_max_age",
                 "at least 1"},
        BadInput{"jacobian max rate above one half", "max_newton_iterations: 25",
                 "max_newton_iterations: 25\n    jacobian_max_rate: 0.7", "simulation.newmark.jacobian_max_rate",
                 "(0, 0.5]"},
        BadInput{"unknown line type", "type: chain, length: 835.5, anchor: anchor1",
                 "type: chain2, length: 835.5, anchor: anchor1", "mooring.lines[0].type",
                 "unknown line type \"chain2\""}),
    [](const auto& info) {
      std::string name = info.param.name;
      std::replace(name.begin(), name.end(), ' ', '_');
      return name;
    });

TEST_F(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("statics").status, 2);
  EXPECT_EQ(run("statics " + cases + "oc4-semi.yaml --bogus").status, 2);
  const Result r = run("run " + cases + "oc4-semi.yaml --set simulation.dtt=0.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("simulation.dtt"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace floatdyn
