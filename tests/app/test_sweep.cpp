// floatdyn sweep end to end on 8 short OC4 JONSWAP runs (Hs x Tp x seed): the case files of a serial sweep, of
// a sweep under `mpirun -n 2`, and of a sweep killed after some cases and resumed, are bit for bit the files of
// the 8 individual `floatdyn run`s with the same --set values (every dataset; the effective model text); the
// summary's statistics are those of the case files; bad sweep input exits 2 naming the file and key and writes
// nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "src/io/hdf5_file.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string binary = FLOATDYN_BINARY;
const std::string cases_dir = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/";

// The 8 cases, in the sweep's order (first key slowest).
const char* const grid_values[8][3] = {{"2", "8", "1"},  {"2", "8", "2"},  {"2", "10", "1"}, {"2", "10", "2"},
                                       {"4", "8", "1"},  {"4", "8", "2"},  {"4", "10", "1"}, {"4", "10", "2"}};
const char* const common_sets[] = {"simulation.duration=20", "simulation.dt=0.1", "simulation.output_dt=0.5",
                                   "environment.waves.ramp_time=5", "environment.waves.components=40"};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Every dataset path of an HDF5 file.
std::vector<std::string> dataset_paths(const std::string& file) {
  const hdf5::File h5 = hdf5::open_for_reading(file);
  std::vector<std::string> out;
  const auto visit = [](hid_t loc, const char* name, const H5L_info_t*, void* data) -> herr_t {
    H5O_info_t info;
    if (H5Oget_info_by_name(loc, name, &info, H5P_DEFAULT) >= 0 && info.type == H5O_TYPE_DATASET)
      static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  H5Lvisit(h5.id(), H5_INDEX_NAME, H5_ITER_INC, visit, &out);
  return out;
}

// Every dataset bit for bit, except wall times; and the effective model text.
void expect_same_results(const std::string& a, const std::string& b) {
  const std::vector<std::string> paths = dataset_paths(a);
  ASSERT_EQ(paths, dataset_paths(b)) << a << " vs " << b;
  ASSERT_GT(paths.size(), 10u);
  for (const std::string& p : paths) {
    if (p.find("wall_time") != std::string::npos) continue;
    const std::vector<double> x = read_dataset(a, p), y = read_dataset(b, p);
    ASSERT_EQ(x.size(), y.size()) << p;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0) << p << " differs: " << a << " vs " << b;
  }
  EXPECT_EQ(read_string_attribute(a, "/", "model"), read_string_attribute(b, "/", "model"));
  EXPECT_EQ(read_string_attribute(a, "/", "status"), "complete");
}

std::vector<std::string> text_column(const std::string& file, const std::string& path) {
  const hdf5::File h5 = hdf5::open_for_reading(file);
  const hdf5::Dataset d = hdf5::Dataset::open(h5, path);
  const std::vector<hsize_t> dims = hdf5::Dataspace::of(d).dims();
  std::vector<char*> raw(dims.at(0));
  const hdf5::Datatype type = hdf5::Datatype::variable_string();
  d.read(type.id(), raw.data());
  std::vector<std::string> out(raw.begin(), raw.end());
  const hdf5::Dataspace space = hdf5::Dataspace::of(d);
  H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, raw.data());
  return out;
}

class Sweep : public ::testing::Test {
 protected:
  // The base model and the sweep file, once for the suite.
  static void SetUpTestSuite() {
    std::string pattern = (fs::temp_directory_path() / "floatdyn-sweep-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    std::ofstream(dir_ / "base.yaml") << "extends: " << cases_dir << "oc4-semi-jonswap.yaml\n";
    std::ofstream sweep(dir_ / "sweep.yaml");
    sweep << "model: base.yaml\nset:\n";
    for (const char* s : common_sets) {
      const std::string a = s;
      sweep << "  " << a.substr(0, a.find('=')) << ": " << a.substr(a.find('=') + 1) << "\n";
    }
    sweep << "grid:\n  environment.waves.hs: [2, 4]\n  environment.waves.tp: [8, 10]\n  environment.waves.seed: [1, 2]\n"
          << "statistics: {from: 5, sn_slope: 3}\n";
    sweep.close();
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // The 8 individual runs (ctest runs each test in its own process: only the tests that compare make them).
  static void run_individually() {
    for (int i = 0; i < 8; ++i) {
      std::string command = binary + " run " + (dir_ / "base.yaml").string() + " --quiet -o " + run_file(i);
      for (const char* s : common_sets) command += std::string(" --set ") + s;
      command += std::string(" --set environment.waves.hs=") + grid_values[i][0] + " --set environment.waves.tp=" +
                 grid_values[i][1] + " --set environment.waves.seed=" + grid_values[i][2];
      ASSERT_EQ(shell(command), 0) << command;
    }
  }

  static std::string run_file(int i) { return (dir_ / ("run-" + std::to_string(i) + ".h5")).string(); }
  static std::string case_path(const fs::path& out, int i) {
    char name[32];
    std::snprintf(name, sizeof name, "case-%04d.h5", i);
    return (out / name).string();
  }
  static std::string sweep_command(const fs::path& out, const std::string& extra = "") {
    return binary + " sweep " + (dir_ / "sweep.yaml").string() + " -o " + out.string() + " " + extra + " >" +
           (out.string() + ".out") + " 2>" + (out.string() + ".err");
  }
  static void expect_cases_equal_runs(const fs::path& out) {
    run_individually();
    for (int i = 0; i < 8; ++i) expect_same_results(case_path(out, i), run_file(i));
    const std::string summary = (out / "summary.h5").string();
    EXPECT_EQ(read_string_attribute(summary, "/", "status"), "complete");
    EXPECT_EQ(text_column(summary, "cases/status"), std::vector<std::string>(8, "ok"));
    EXPECT_EQ(text_column(summary, "settings/environment.waves.tp"),
              (std::vector<std::string>{"8", "8", "10", "10", "8", "8", "10", "10"}));
    // The summary's statistics are those of the case files over t >= 5 s.
    const std::vector<double> mean = read_dataset(summary, "channels/line1.fairlead_tension/mean");
    const std::vector<double> max = read_dataset(summary, "channels/line1.fairlead_tension/max");
    const std::vector<double> del = read_dataset(summary, "channels/line1.fairlead_tension/del");
    for (int i = 0; i < 8; ++i) {
      const std::vector<double> t = read_dataset(case_path(out, i), "time");
      const std::vector<double> x = read_dataset(case_path(out, i), "mooring/line1/fairlead_tension");
      double sum = 0.0, largest = -1e300;
      int n = 0;
      for (size_t k = 0; k < t.size(); ++k)
        if (t[k] >= 5.0) sum += x[k], largest = std::max(largest, x[k]), ++n;
      EXPECT_NEAR(mean[size_t(i)], sum / n, 1e-9 * std::abs(sum / n));
      EXPECT_EQ(max[size_t(i)], largest);
      EXPECT_GT(del[size_t(i)], 0.0);
    }
    // Hs 4 m gives larger tension ranges than Hs 2 m in the same sea (tp, seed): the DEL grows with Hs.
    for (int i = 0; i < 4; ++i) EXPECT_GT(del[size_t(i + 4)], 1.5 * del[size_t(i)]);
    for (const fs::directory_entry& e : fs::directory_iterator(out))
      EXPECT_NE(e.path().filename().string().front(), '.') << "left behind: " << e.path();
  }

  static fs::path dir_;
};

fs::path Sweep::dir_;

TEST_F(Sweep, SerialSweepGivesTheIndividualRunsBitForBit) {
  const fs::path out = dir_ / "serial";
  ASSERT_EQ(shell(sweep_command(out, "--jobs 1")), 0) << slurp(out.string() + ".err");
  expect_cases_equal_runs(out);
  // The case file stores its settings.
  EXPECT_NE(read_string_attribute(case_path(out, 5), "/", "sweep_settings")
                .find("environment.waves.hs=4; environment.waves.tp=8; environment.waves.seed=2"),
            std::string::npos);
}

#ifdef FLOATDYN_MPIEXEC
TEST_F(Sweep, MpiSweepOnTwoRanksGivesTheIndividualRunsBitForBit) {
  const fs::path out = dir_ / "mpi";
  const std::string mpirun = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + FLOATDYN_MPIEXEC +
                             " -n 2 --oversubscribe ";
  ASSERT_EQ(shell(mpirun + sweep_command(out)), 0) << slurp(out.string() + ".err");
  expect_cases_equal_runs(out);
  EXPECT_EQ(read_dataset(out / "summary.h5", "cases/wall_time").size(), 8u);
}
#endif

// Killed (SIGKILL, no chance to clean up) once 3 cases are complete: the case files under their final names are
// complete ones only; --resume keeps them (marked resumed), runs the rest, and every case equals its run.
TEST_F(Sweep, KilledSweepResumesToTheSameResults) {
  const fs::path out = dir_ / "killed";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + sweep_command(out, "--jobs 1")).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(case_path(out, 2)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the orphaned case ends on its SIGTERM
  int before = 0;
  for (int i = 0; i < 8; ++i)
    if (fs::exists(case_path(out, i))) {
      EXPECT_EQ(read_string_attribute(case_path(out, i), "/", "status"), "complete");
      ++before;
    }
  ASSERT_GE(before, 3);
  ASSERT_LT(before, 8) << "the sweep ended before it was killed";
  EXPECT_FALSE(fs::exists(out / "summary.h5"));
  ASSERT_EQ(shell(sweep_command(out, "--jobs 2 --resume")), 0) << slurp(out.string() + ".err");
  expect_cases_equal_runs(out);
  const std::vector<double> resumed = read_dataset(out / "summary.h5", "cases/resumed");
  double kept = 0.0;
  for (double r : resumed) kept += r;
  EXPECT_EQ(kept, before);
}

// A case whose run fails (Newton cannot meet a tolerance of 1e-30 in one iteration) is marked failed with the
// run's error line, the others complete, and the sweep exits 1.
TEST_F(Sweep, FailingCaseIsMarkedFailedAndTheSweepGoesOn) {
  std::ofstream(dir_ / "failing.yaml")
      << "model: base.yaml\nset: {simulation.duration: 5, simulation.output_dt: 0.5, simulation.dt: 0.1}\n"
      << "cases:\n  - {simulation.newmark.newton_tolerance: 1.0e-30, simulation.newmark.max_newton_iterations: 1}\n"
      << "  - {environment.waves.hs: 2}\n";
  const fs::path out = dir_ / "failing";
  EXPECT_EQ(shell(binary + " sweep " + (dir_ / "failing.yaml").string() + " -o " + out.string() + " >/dev/null 2>&1"), 1);
  const std::string summary = (out / "summary.h5").string();
  EXPECT_EQ(read_string_attribute(summary, "/", "status"), "1 of 2 cases failed");
  EXPECT_EQ(text_column(summary, "cases/status"), (std::vector<std::string>{"failed", "ok"}));
  EXPECT_NE(text_column(summary, "cases/message")[0].find("Newton did not converge"), std::string::npos);
  EXPECT_TRUE(std::isnan(read_dataset(summary, "channels/surge/mean")[0]));
  EXPECT_FALSE(fs::exists(case_path(out, 0)));
  EXPECT_EQ(read_string_attribute(case_path(out, 1), "/", "status"), "complete");
}

// Bad input: one line naming the sweep file and the key, exit 2, no folder made.
TEST_F(Sweep, BadInputNamesTheFileAndKeyAndWritesNothing) {
  const auto expect_refused = [&](const std::string& name, const std::string& text, const std::string& key) {
    std::ofstream(dir_ / name) << text;
    const fs::path out = dir_ / ("out-" + name);
    EXPECT_EQ(shell(binary + " sweep " + (dir_ / name).string() + " -o " + out.string() + " 2>" + out.string() +
                    ".err >/dev/null"),
              2);
    const std::string err = slurp(out.string() + ".err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(name + ": " + key), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(out)) << name;
  };
  expect_refused("misspelt.yaml", "model: base.yaml\ngird: {environment.waves.hs: [1, 2]}\n", "gird: unknown key");
  expect_refused("no-such-key.yaml", "model: base.yaml\ngrid: {environment.waves.hss: [1, 2]}\n",
                 "grid.environment.waves.hss[0]: case 0: --set environment.waves.hss=1");
  expect_refused("empty-grid.yaml", "model: base.yaml\ngrid: {environment.waves.hs: []}\n",
                 "grid.environment.waves.hs: expected a non-empty list");
  expect_refused("bad-value.yaml", "model: base.yaml\ncases: [{environment.waves.hs: 2}, {environment.waves.hs: -1}]\n",
                 "cases[1].environment.waves.hs: case 1:");
  expect_refused("channel.yaml", "model: base.yaml\ncases: [{environment.waves.hs: 2}]\nstatistics: {channels: [line9.fairlead_tension]}\n",
                 "statistics.channels[0]: expected one of");
}

}  // namespace
}  // namespace floatdyn
