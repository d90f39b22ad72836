// The floatdyn executable end to end: statics and catenary outputs against MODEL §7, a run's HDF5 file,
// a killed run's file, and every class of bad input (message naming file and key, exit status 2, no file).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "src/io/hdf5_file.hpp"
#include "tests/support/test_names.hpp"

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

// MoorDyn's axial damping convention: BA = -0.8 on the chain resolves per line to 0.8 L_e sqrt(EA w) (N s,
// models/mooring/line_type.hpp), so lines of 50 and 20 elements get different BA; `check` prints it and its
// fraction of critical, a run stores both on the line's group. A zeta beyond 10 and a non-number exit 2 naming
// the key.
TEST_F(Cli, NegativeAxialDampingIsAFractionOfCriticalResolvedPerLine) {
  const std::string deck = cases + "oc4-semi.yaml --mooring dynamic --set mooring.line_types[0].axial_damping=-0.8 "
                                   "--set mooring.lines[1].elements=20";
  const Result r = run("check " + deck + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const double ea = 7.536e8, w = 113.35, length = 835.5;
  for (int line = 0; line < 3; ++line) {
    const int n = line == 1 ? 20 : 50;
    EXPECT_EQ(json_number(r.out, "elements", line), n);
    EXPECT_NEAR(json_number(r.out, "axial_damping", line), 0.8 * length / n * std::sqrt(ea * w),
                1e-5 * 0.8 * length / n * std::sqrt(ea * w));
    EXPECT_NEAR(json_number(r.out, "axial_damping_ratio", line), 0.8, 1e-5);
    EXPECT_NEAR(json_number(r.out, "axial_mode_frequency", line), 2.0 / (length / n) * std::sqrt(ea / w) / (2 * std::numbers::pi),
                1e-4);
  }
  const Result text = run("check " + deck);
  EXPECT_NE(text.out.find("20 elements of 41.775 m; axial damping BA"), std::string::npos) << text.out;
  const Result made = run("run " + deck + " --quiet -o " + (dir_ / "r.h5").string() + " --set simulation.duration=0.25");
  ASSERT_EQ(made.status, 0) << made.err;
  const hdf5::File file = hdf5::open_for_reading((dir_ / "r.h5").string());
  const auto attribute = [&](const std::string& line, const std::string& name) {
    double x = 0.0;
    const hdf5::Attribute a = hdf5::Attribute::open(hdf5::Object::open(file, "mooring/" + line), name);
    EXPECT_GE(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &x), 0);
    return x;
  };
  EXPECT_EQ(attribute("line2", "elements"), 20);
  EXPECT_NEAR(attribute("line2", "axial_damping"), 0.8 * length / 20 * std::sqrt(ea * w), 1e-3);
  EXPECT_NEAR(attribute("line1", "axial_damping"), 0.8 * length / 50 * std::sqrt(ea * w), 1e-3);
  EXPECT_NEAR(attribute("line1", "axial_damping_ratio"), 0.8, 1e-12);
  for (const std::string value : {"-10.5", "abc", "-1.2e7"}) {
    const fs::path bad_deck =
        write("bad.yaml", "extends: " + cases + "oc4-line-surge.yaml\nmooring:\n  line_types:\n    - {name: chain, "
                          "diameter: 0.0766, mass_per_length: 113.35, EA: 7.536e8, axial_damping: " + value + "}\n");
    const Result bad = run("check " + bad_deck.string());
    EXPECT_EQ(bad.status, 2) << value;
    EXPECT_NE(bad.err.find("bad.yaml"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("mooring.line_types[0].axial_damping"), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
}

// MODEL §6 linear hydrostatic and mooring stiffness of OC4 [Robertson et al. 2014] from `check --json`.
// decay --json: the per-cycle ratios (their first three average to damping_ratio), the release cycle on its
// own (the largest: quadratic drag on the largest amplitude), and the band-passed analysis. OC4 heave is nearly
// uncoupled, so band-passing about it leaves the 3-cycle ratio and the quadratic coefficient within 2 and 5 %
// (1.0 and 2.0 % here); single cycles move by up to 3.5 %, as the drag's odd harmonics are filtered out of the
// peaks (5 % allowed).
TEST_F(Cli, DecayJsonReportsCyclesReleaseAndBandPassed) {
  const Result r = run("decay " + cases + "oc4-semi.yaml --dof heave --amplitude 1 --duration 250 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string raw = r.out.substr(0, r.out.find("\"band_passed\""));
  const std::string filtered = r.out.substr(r.out.find("\"band_passed\""));
  std::vector<double> cycles, filtered_cycles;
  for (int i = 0; i < 6; ++i) {
    cycles.push_back(json_number(raw, "damping_ratio", i + 1));  // occurrence 0 is the 3-cycle mean
    filtered_cycles.push_back(json_number(filtered, "damping_ratio", i + 1));
  }
  EXPECT_NEAR((cycles[0] + cycles[1] + cycles[2]) / 3.0, json_number(raw, "damping_ratio"), 1e-12);
  EXPECT_GT(json_number(raw, "release_damping_ratio"), cycles[0]);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(filtered_cycles[i] / cycles[i], 1.0, 0.05) << "cycle " << i;
  EXPECT_NEAR(json_number(filtered, "damping_ratio") / json_number(raw, "damping_ratio"), 1.0, 0.02);
  EXPECT_NEAR(json_number(filtered, "quadratic_coefficient") / json_number(raw, "quadratic_coefficient"), 1.0, 0.05);
  EXPECT_NEAR(json_number(filtered, "period") / json_number(raw, "period"), 1.0, 2e-3);
  EXPECT_NE(filtered.find("\"band\":["), std::string::npos);

  // The work of the damping (J): drag alone on this deck (quasi-static lines, no radiation or Rayleigh), and by
  // conservation of energy no more than the potential (1/2) K33 A0^2 at the release and at least its drop to the
  // last cycle's amplitude (the platform is at rest at a peak, and loses energy after it).
  const Result c = run("check " + cases + "oc4-semi.yaml --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const std::regex diagonal("\"total_stiffness_diagonal\":\\[([^,]+),([^,]+),([^,]+),");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(c.out, m, diagonal)) << c.out;
  const double k33 = std::stod(m[3]);
  const double released = 0.5 * k33 * 1.0 * 1.0;  // J, 1 m
  const std::string cycles_text = raw.substr(raw.find("\"cycles\""));
  double last_amplitude = 0.0;
  for (int i = 0;; ++i) {
    try {
      last_amplitude = json_number(cycles_text, "amplitude", i);
    } catch (const std::runtime_error&) {
      break;
    }
  }
  const double drag = json_number(raw, "platform_drag");
  EXPECT_LT(-drag, released);
  EXPECT_GT(-drag, released - 0.5 * k33 * last_amplitude * last_amplitude);
  EXPECT_EQ(json_number(raw, "radiation"), 0.0);
  EXPECT_EQ(json_number(raw, "line_axial_damping"), 0.0);
}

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

// The spectrum of a regular-wave run: the wave's variance (H/2)^2 / 2 and its peak at the wave period; in a
// band about it, the response per unit wave.
TEST_F(Cli, SpectrumOfARegularWaveRunAndInABand) {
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

  // --band about the wave's frequency: the wave's own response per unit wave is 1, and surge's is its
  // amplitude per unit wave amplitude, read here from the time series after t = 40 s by a least-squares fit of
  // c0 + c1 cos(w t) + c2 sin(w t) (the record also holds the slow surge mode's transient, 109 s).
  const Result b = run("spectrum " + out.string() + " --from 40 --segment 120 --band 0.05,0.1 --json");
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string wave_band = b.out.substr(b.out.find("\"band\"", b.out.find("\"wave_elevation\"")));
  EXPECT_NEAR(json_number(wave_band, "response_per_wave"), 1.0, 1e-12);
  EXPECT_NEAR(json_number(wave_band, "peak_frequency") * 14.1, 1.0, 3e-2);
  const std::vector<double> time = read_dataset(out.string(), "time");
  const std::vector<double> position = read_dataset(out.string(), "platform/position");
  auto amplitude_at_wave_period = [&](const std::vector<double>& x, size_t stride) {
    double n[3][3] = {}, r[3] = {};
    for (size_t k = 0; k < time.size(); ++k) {
      if (time[k] < 40.0) continue;
      const double row[3] = {1.0, std::cos(2 * std::numbers::pi * time[k] / 14.1), std::sin(2 * std::numbers::pi * time[k] / 14.1)};
      for (int i = 0; i < 3; ++i) {
        r[i] += row[i] * x[stride * k];
        for (int j = 0; j < 3; ++j) n[i][j] += row[i] * row[j];
      }
    }
    for (int i = 0; i < 3; ++i)  // Gaussian elimination of the 3 x 3 normal equations
      for (int j = i + 1; j < 3; ++j) {
        const double f = n[j][i] / n[i][i];
        for (int c = 0; c < 3; ++c) n[j][c] -= f * n[i][c];
        r[j] -= f * r[i];
      }
    const double c2 = r[2] / n[2][2], c1 = (r[1] - n[1][2] * c2) / n[1][1];
    return std::hypot(c1, c2);
  };
  const double surge_per_wave =
      amplitude_at_wave_period(position, 6) / amplitude_at_wave_period(read_dataset(out.string(), "waves/elevation"), 1);
  const std::string surge_band = b.out.substr(b.out.find("\"band\"", b.out.find("\"surge\"")));
  EXPECT_NEAR(json_number(surge_band, "response_per_wave") / surge_per_wave, 1.0, 3e-2);
  // The whole spectrum's figures are the same with and without --band.
  EXPECT_EQ(json_number(b.out.substr(b.out.find("\"wave_elevation\"")), "m0"), json_number(part, "m0"));
  const Result bad = run("spectrum " + out.string() + " --band 0.1,0.05");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_NE(bad.err.find("--band"), std::string::npos) << bad.err;
}

// Runs that end early: a complete short run is the reference every row of an ended run must equal bit for bit
// (a regular wave: no input depends on the duration, so a longer run's first rows are the shorter run's rows).
class EndedRun : public Cli {
 protected:
  static constexpr double reference_duration = 30.0;  // s, 121 rows at output_dt 0.25 s
  static void SetUpTestSuite() {
    std::string pattern = (fs::temp_directory_path() / "floatdyn-reference-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    reference_dir_ = pattern;
    const std::string command = binary + " run " + cases + "oc4-semi-regular.yaml --quiet -o " + reference().string() +
                                " --set simulation.duration=" + std::to_string(reference_duration);
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  static void TearDownTestSuite() { fs::remove_all(reference_dir_); }
  static fs::path reference() { return reference_dir_ / "reference.h5"; }

  // `floatdyn run oc4-semi-regular.yaml -o out` for 3000 s, as a child; returns once at least `rows` rows
  // can be read from out (or after 60 s), with the rows seen in *seen.
  pid_t start_long_run(const fs::path& out, size_t rows, size_t* seen) const {
    const pid_t child = fork();
    if (child == 0) {
      const std::string model = cases + "oc4-semi-regular.yaml";
      const std::string file = out.string();
      const std::string err = (dir_ / "stderr").string();
      std::freopen(err.c_str(), "w", stderr);
      // As at a terminal: a suite started from a non-interactive shell's background job inherits SIGINT ignored,
      // and floatdyn rightly keeps an ignored signal ignored (ctest's own launcher resets them; a bare test
      // binary does not).
      signal(SIGINT, SIG_DFL);
      signal(SIGTERM, SIG_DFL);
      execl(binary.c_str(), binary.c_str(), "run", model.c_str(), "-o", file.c_str(), "--quiet", "--set",
            "simulation.duration=3000", static_cast<char*>(nullptr));
      _exit(127);
    }
    *seen = 0;
    for (int i = 0; i < 1200 && *seen < rows; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      try {
        *seen = read_dataset(out.string(), "time").size();
      } catch (const std::exception&) {
      }
    }
    return child;
  }

  // Every dataset of the ended run has the same number of rows, and each row equals the reference's.
  static size_t expect_rows_of_the_reference(const fs::path& out) {
    const size_t rows = read_dataset(out.string(), "time").size();
    const size_t compared = std::min<size_t>(rows, read_dataset(reference().string(), "time").size());
    for (const std::string dataset : {"time", "platform/position", "platform/velocity", "platform/acceleration",
                                      "waves/elevation", "mooring/line1/fairlead_tension",
                                      "mooring/line3/anchor_tension"}) {
      std::vector<hsize_t> dims;
      const std::vector<double> ended = read_dataset(out.string(), dataset, &dims);
      EXPECT_EQ(dims.at(0), rows) << dataset;
      const std::vector<double> full = read_dataset(reference().string(), dataset);
      const size_t width = ended.size() / rows;
      size_t first_difference = 0;
      while (first_difference < compared * width && ended[first_difference] == full[first_difference]) ++first_difference;
      EXPECT_EQ(first_difference, compared * width) << dataset << ": the first differing entry";
    }
    return compared;
  }

  void expect_interrupted(int signal, const std::string& name) {
    const fs::path out = dir_ / "interrupted.h5";
    size_t seen = 0;
    const pid_t child = start_long_run(out, 64, &seen);
    ASSERT_GT(child, 0);
    kill(child, signal);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_GE(seen, 64u) << "the run did not flush rows in time";
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("interrupted by " + name), std::string::npos) << err;
    // Every row computed before the signal is in the file, also those after the last periodic flush.
    const std::vector<double> time = read_dataset(out.string(), "time");
    ASSERT_GE(time.size(), seen);
    for (size_t i = 0; i < time.size(); ++i) ASSERT_EQ(time[i], 0.25 * static_cast<double>(i));
    const std::string file_status = read_string_attribute(out.string(), "/", "status");
    std::ostringstream expected;
    expected.precision(12);
    expected << "interrupted at t = " << time.back() << " s (" << name << ")";
    EXPECT_EQ(file_status, expected.str());
    EXPECT_GT(read_dataset(out.string(), "solver/steps").at(0), 0.0);
    EXPECT_GE(expect_rows_of_the_reference(out), 64u);
  }

  static fs::path reference_dir_;
};

fs::path EndedRun::reference_dir_;

TEST_F(EndedRun, AKilledRunLeavesItsFlushedRowsReadable) {
  const fs::path out = dir_ / "killed.h5";
  size_t seen = 0;
  const pid_t child = start_long_run(out, 64, &seen);
  ASSERT_GT(child, 0);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(seen, 64u) << "the run did not flush rows in time";
  EXPECT_GE(read_dataset(out.string(), "time").size(), seen);
  EXPECT_GE(expect_rows_of_the_reference(out), 64u);
  EXPECT_EQ(read_string_attribute(out.string(), "/", "status"), "running");
}

TEST_F(EndedRun, SigintEndsTheRunWithEveryRowAndExitStatus130) { expect_interrupted(SIGINT, "SIGINT"); }

TEST_F(EndedRun, SigtermEndsTheRunWithEveryRowAndExitStatus143) { expect_interrupted(SIGTERM, "SIGTERM"); }

// -o FILE: an input of the same command is refused by identity (another spelling, a link), so is a directory
// or a path that cannot be created; exit 2, one line naming -o and the path, every input unchanged.
TEST_F(Cli, AnOutputThatIsAnInputIsRefused) {
  const fs::path base = write("base.yaml", slurp(cases + "oc4-semi.yaml"));
  const fs::path model = write("model.yaml", "extends: base.yaml\nsimulation: {duration: 0.5}\n");
  std::string record = "# t eta\n";
  for (int i = 0; i <= 400; ++i) record += std::to_string(0.25 * i) + " " + std::to_string(0.5 * std::sin(0.1 * i)) + "\n";
  const fs::path table = write("eta.txt", record);
  const std::string with_record = model.string() + " --set \"environment.waves={type: record, file: eta.txt}\"";
  fs::create_hard_link(model, dir_ / "hard.yaml");
  fs::create_symlink(base, dir_ / "soft.yaml");
  const fs::path results = dir_ / "results.h5";
  ASSERT_EQ(run("run " + model.string() + " --quiet -o " + results.string()).status, 0);
  const std::map<fs::path, std::string> before = {
      {model, slurp(model)}, {base, slurp(base)}, {table, slurp(table)}, {results, slurp(results)}};
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"run " + model.string() + " -o", model.string()},
      {"run " + model.string() + " -o", (dir_ / "." / "model.yaml").string()},
      {"run " + model.string() + " -o", (dir_ / "hard.yaml").string()},
      {"run " + model.string() + " -o", (dir_ / "soft.yaml").string()},
      {"run " + model.string() + " -o", base.string()},
      {"run " + with_record + " -o", table.string()},
      {"rao " + model.string() + " --periods 10 --height 2 -o", base.string()},
      {"spectrum " + results.string() + " -o", results.string()},
      {"spectrum " + results.string() + " -o", (dir_ / ".." / dir_.filename() / "results.h5").string()}};
  for (const auto& [command, output] : refused) {
    const Result r = run(command + " " + output);
    EXPECT_EQ(r.status, 2) << command << " " << output << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("-o: \"" + output + "\" is an input"), std::string::npos) << r.err;
  }
  for (const auto& [file, text] : before) EXPECT_EQ(slurp(file), text) << file;
}

TEST_F(Cli, AnOutputThatCannotBeCreatedIsAnInputError) {
  const std::string model = cases + "oc4-semi.yaml --set simulation.duration=0.25";
  for (const std::string& output : {dir_.string(), (dir_ / "missing" / "out.h5").string(), std::string("/dev/null")}) {
    const Result r = run("run " + model + " -o " + output);
    EXPECT_EQ(r.status, 2) << output << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("-o: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\"" + output + "\""), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("H5F"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

// An unrelated existing file is replaced, but only by a run that started: a run refused at input (or one whose
// start fails) leaves it as it was, and no temporary file is left behind either way.
TEST_F(Cli, AnExistingOutputIsReplacedOnlyByARunThatStarted) {
  const fs::path out = write("out.h5", "the previous results\n");
  const std::string model = cases + "oc4-semi-regular.yaml --quiet -o " + out.string();
  const Result refused = run("run " + model + " --set simulation.dt=-1");
  EXPECT_EQ(refused.status, 2) << refused.err;
  const Result failed_start = run("run " + model + " --set environment.depth=20");
  EXPECT_NE(failed_start.status, 0);
  EXPECT_EQ(slurp(out), "the previous results\n");
  const Result r = run("run " + model + " --set simulation.duration=1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_dataset(out.string(), "time").size(), 5u);
  EXPECT_EQ(read_string_attribute(out.string(), "/", "status"), "complete");
  for (const fs::directory_entry& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  const Result help = run("run --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("an existing FILE is replaced"), std::string::npos) << help.out;
}

struct BadInput {
  const char* name;
  const char* replace;   // text in oc4-semi.yaml ...
  const char* with;      // ... replaced by this
  const char* key_path;  // expected in the message
  const char* expected;  // expected in the message
};

void PrintTo(const BadInput& c, std::ostream* out) { *out << c.name; }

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
    [](const auto& info) { return testing::test_name(info.param.name); });

TEST_F(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("statics").status, 2);
  EXPECT_EQ(run("statics " + cases + "oc4-semi.yaml --bogus").status, 2);
  const Result r = run("run " + cases + "oc4-semi.yaml --set simulation.dtt=0.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("simulation.dtt"), std::string::npos) << r.err;
}

// Issue 10 item 4: force components in the prescribed-motion mode (no platform, so no platform forces) are an
// input error, not a failed file with no rows.
TEST_F(Cli, ForceComponentsOrPowerWithAPrescribedMotionAreAnInputError) {
  const fs::path out = dir_ / "out.h5";
  const Result r = run("run " + cases + "oc4-line-surge.yaml -o " + out.string() +
                       " --set simulation.output.force_components=true");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("simulation.output.force_components"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const Result power = run("run " + cases + "oc4-line-surge.yaml -o " + out.string() + " --set simulation.output.power=true");
  EXPECT_EQ(power.status, 2) << power.err;
  EXPECT_NE(power.err.find("simulation.output.power"), std::string::npos) << power.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace floatdyn
