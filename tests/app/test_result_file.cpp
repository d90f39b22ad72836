#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>

#include "src/io/hdf5_file.hpp"
#include "src/io/result_file.hpp"

namespace floatdyn {
namespace {

// A file name of its own per test and process (other engineers may run this binary at the same time).
std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "floatdyn_" + name + "_" + std::to_string(::getpid()) + ".h5";
}

double time_value(long row) { return 0.05 * static_cast<double>(row); }
double q_value(long row, int column) {
  return std::sin(0.01 * static_cast<double>(row) + column) * (column + 1);
}

struct Layout {
  int time;
  int q;
};

Layout declare_layout(ResultFile& file) {
  return {file.declare({"time", 1, "s", "simulation time"}),
          file.declare({"platform/q", 6, "m, m, m, rad, rad, rad", "platform position and attitude"})};
}

void append_row(ResultFile& file, const Layout& layout, long row) {
  const double t = time_value(row);
  std::vector<double> q(6);
  for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(j)] = q_value(row, j);
  file.append(layout.time, &t);
  file.append(layout.q, q.data());
  file.end_row();
}

// Every value of the two datasets equals what append_row wrote; returns the number of rows.
long expect_rows_intact(const std::string& path) {
  std::vector<hsize_t> dims;
  const std::vector<double> t = read_dataset(path, "time", &dims);
  EXPECT_EQ(dims.size(), 1u);
  const long rows = static_cast<long>(t.size());
  for (long i = 0; i < rows; ++i) EXPECT_EQ(t[static_cast<std::size_t>(i)], time_value(i)) << "row " << i;
  const std::vector<double> q = read_dataset(path, "platform/q", &dims);
  EXPECT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims.back(), 6u);
  for (std::size_t k = 0; k < q.size(); ++k)
    EXPECT_EQ(q[k], q_value(static_cast<long>(k / 6), static_cast<int>(k % 6))) << "entry " << k;
  return rows;
}

TEST(ResultFile, WritesRowsAndReadsThemBackExactly) {
  const std::string path = temp_path("complete");
  {
    ResultFile file(path);
    file.set_root_attribute("model", "environment:\n  depth: 200\n");
    file.set_root_attribute("gravity", 9.80665);
    const Layout layout = declare_layout(file);
    file.start();
    for (long i = 0; i < 1000; ++i) append_row(file, layout, i);
    EXPECT_EQ(file.rows(), 1000);
    file.finish({{"solver/steps", 1000.0}, {"solver/wall_time[s]", 1.25}},
                {{"command_line", "floatdyn run oc4.yaml"}, {"solver/method", "newmark"}});
  }
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_dataset(path, "time", &dims).size(), 1000u);
  EXPECT_EQ(dims, (std::vector<hsize_t>{1000}));
  EXPECT_EQ(read_dataset(path, "platform/q", &dims).size(), 6000u);
  EXPECT_EQ(dims, (std::vector<hsize_t>{1000, 6}));
  EXPECT_EQ(expect_rows_intact(path), 1000);

  EXPECT_EQ(read_string_attribute(path, "/", "status"), "complete");
  EXPECT_EQ(read_string_attribute(path, "/", "model"), "environment:\n  depth: 200\n");
  EXPECT_EQ(read_string_attribute(path, "/", "command_line"), "floatdyn run oc4.yaml");
  EXPECT_EQ(read_string_attribute(path, "time", "units"), "s");
  EXPECT_EQ(read_string_attribute(path, "platform/q", "units"), "m, m, m, rad, rad, rad");
  EXPECT_EQ(read_string_attribute(path, "platform/q", "description"), "platform position and attitude");
  EXPECT_EQ(read_string_attribute(path, "solver", "method"), "newmark");
  EXPECT_EQ(read_dataset(path, "solver/steps", &dims), (std::vector<double>{1000.0}));
  EXPECT_TRUE(dims.empty());
  EXPECT_EQ(read_dataset(path, "solver/wall_time"), (std::vector<double>{1.25}));
  EXPECT_EQ(read_string_attribute(path, "solver/wall_time", "units"), "s");

  const hid_t h5 = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(h5, 0) << "a finished file opens without SWMR";
  const hid_t gravity = H5Aopen(h5, "gravity", H5P_DEFAULT);
  double g = 0;
  EXPECT_GE(H5Aread(gravity, H5T_NATIVE_DOUBLE, &g), 0);
  EXPECT_EQ(g, 9.80665);
  H5Aclose(gravity);
  H5Fclose(h5);
  std::filesystem::remove(path);
}

TEST(ResultFile, FailKeepsEveryRowAndRecordsTheReason) {
  const std::string path = temp_path("failed");
  {
    ResultFile file(path, 10);
    const Layout layout = declare_layout(file);
    file.start();
    for (long i = 0; i < 25; ++i) append_row(file, layout, i);
    file.fail("Newton did not converge at t = 1.2 s");
  }
  EXPECT_EQ(expect_rows_intact(path), 25);
  EXPECT_EQ(read_string_attribute(path, "/", "status"), "failed: Newton did not converge at t = 1.2 s");
  std::filesystem::remove(path);
}

TEST(ResultFile, ClosedWithoutFinishIsMarkedFailed) {
  const std::string path = temp_path("unfinished");
  {
    ResultFile file(path, 10);
    const Layout layout = declare_layout(file);
    file.start();
    for (long i = 0; i < 13; ++i) append_row(file, layout, i);
  }
  EXPECT_EQ(expect_rows_intact(path), 13);
  EXPECT_EQ(read_string_attribute(path, "/", "status"),
            "failed: result file closed before the end of the run");
  std::filesystem::remove(path);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool partial_files_left(const std::string& path) {
  const std::filesystem::path p(path);
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind("." + p.filename().string() + ".partial", 0) == 0) return true;
  return false;
}

// An existing file is replaced only at start(): until then the new file has a temporary name, and a file
// that never started (given up, failed or destroyed while declaring) is removed without a trace.
TEST(ResultFile, AnExistingFileIsReplacedOnlyAtStart) {
  const std::string path = temp_path("replaced");
  std::ofstream(path) << "previous results";
  {
    ResultFile file(path, 10);
    declare_layout(file);
    EXPECT_EQ(file_text(path), "previous results");
  }
  {
    ResultFile file(path, 10);
    declare_layout(file);
    file.fail("refused");
  }
  EXPECT_EQ(file_text(path), "previous results");
  EXPECT_FALSE(partial_files_left(path));
  {
    ResultFile file(path, 10);
    const Layout layout = declare_layout(file);
    file.start();
    for (long i = 0; i < 3; ++i) append_row(file, layout, i);
    file.finish({}, {});
  }
  EXPECT_EQ(expect_rows_intact(path), 3);
  EXPECT_EQ(read_string_attribute(path, "/", "status"), "complete");
  EXPECT_FALSE(partial_files_left(path));
  std::filesystem::remove(path);
}

// Through a symbolic link the file it points to is replaced and the link stays, as writing through it would.
TEST(ResultFile, ASymbolicLinkIsWrittenThrough) {
  const std::string target = temp_path("link_target"), link = temp_path("link");
  std::ofstream(target) << "previous results";
  std::filesystem::create_symlink(target, link);
  {
    ResultFile file(link, 10);
    const Layout layout = declare_layout(file);
    file.start();
    append_row(file, layout, 0);
    file.finish({}, {}, "interrupted at t = 0 s");
  }
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(expect_rows_intact(target), 1);
  EXPECT_EQ(read_string_attribute(link, "/", "status"), "interrupted at t = 0 s");
  std::filesystem::remove(link);
  std::filesystem::remove(target);
}

TEST(ResultFile, MisuseIsALogicError) {
  const std::string path = temp_path("misuse");
  ResultFile file(path, 10);
  const Layout layout = declare_layout(file);
  const double t = 0;
  EXPECT_THROW(file.append(layout.time, &t), std::logic_error);
  file.start();
  EXPECT_THROW(file.declare({"late", 1, "", ""}), std::logic_error);
  EXPECT_THROW(file.set_root_attribute("late", 1.0), std::logic_error);
  file.append(layout.time, &t);
  EXPECT_THROW(file.append(layout.time, &t), std::logic_error);
  EXPECT_THROW(file.end_row(), std::logic_error);
  EXPECT_THROW(file.append(7, &t), std::out_of_range);
  file.finish({}, {});
  EXPECT_THROW(file.finish({}, {}), std::logic_error);
  EXPECT_EQ(read_string_attribute(path, "/", "status"), "complete");
  std::filesystem::remove(path);
}

TEST(ResultFile, HDF5FailureNamesTheCallAndTheObject) {
  const std::string path = temp_path("errors");
  ResultFile file(path);
  file.declare({"time", 1, "s", ""});
  try {
    file.declare({"time", 1, "s", ""});
    ADD_FAILURE() << "declaring a dataset twice did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("H5Dcreate2 failed for " + path + ":/time", 0), 0u) << e.what();
  }
  file.fail("test");
  std::filesystem::remove(path);
}

// The child: writes rows forever with flush_every = 10 and reports each flushed row count on the pipe
// (which blocks it once the parent stops reading) until the parent kills it.
[[noreturn]] void write_until_killed(const std::string& path, int report) {
  try {
    ResultFile file(path, 10);
    file.set_root_attribute("model", "simulation: {dt: 0.05}\n");
    const Layout layout = declare_layout(file);
    file.start();
    for (long i = 0; i < 1000000; ++i) {
      append_row(file, layout, i);
      const long rows = file.rows();
      if (rows % 10 == 0 && ::write(report, &rows, sizeof rows) != sizeof rows) break;
    }
  } catch (...) {
  }
  ::_exit(3);
}

// Rows of a dataset and its values read with the HDF5 C API (SWMR read: the writer never closed it).
std::vector<double> read_killed(hid_t file, const char* name, std::vector<hsize_t>& dims) {
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(dataset, 0) << name;
  const hid_t space = H5Dget_space(dataset);
  dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t count = 1;
  for (const hsize_t n : dims) count *= n;
  std::vector<double> values(count);
  if (count > 0) {
    EXPECT_GE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  }
  H5Sclose(space);
  H5Dclose(dataset);
  return values;
}

std::string read_status(hid_t file) {
  const hid_t attribute = H5Aopen(file, "status", H5P_DEFAULT);
  EXPECT_GE(attribute, 0);
  const hid_t type = H5Aget_type(attribute);
  char* text = nullptr;
  EXPECT_GE(H5Aread(attribute, type, &text), 0);
  const std::string status = text != nullptr ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attribute);
  return status;
}

void kill_writer_and_check(long flushed_rows_before_kill) {
  const std::string path = temp_path("killed_" + std::to_string(flushed_rows_before_kill));
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_ends[0]);
    write_until_killed(path, pipe_ends[1]);
  }
  ::close(pipe_ends[1]);
  long reported = 0;
  while (reported < flushed_rows_before_kill &&
         ::read(pipe_ends[0], &reported, sizeof reported) == sizeof reported) {
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(pipe_ends[0]);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended by itself";
  ASSERT_GE(reported, flushed_rows_before_kill);

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  ASSERT_GE(file, 0) << "the killed file does not open";
  std::vector<hsize_t> dims;
  const std::vector<double> t = read_killed(file, "time", dims);
  ASSERT_EQ(dims.size(), 1u);
  EXPECT_GE(static_cast<long>(dims[0]), reported);
  EXPECT_EQ(dims[0] % 10, 0u) << "only whole flushes reach the file";
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_EQ(t[i], time_value(static_cast<long>(i))) << "row " << i;
  const std::vector<double> q = read_killed(file, "platform/q", dims);
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_GE(static_cast<long>(dims[0]), reported);
  EXPECT_EQ(dims[0] % 10, 0u);
  for (std::size_t k = 0; k < q.size(); ++k)
    ASSERT_EQ(q[k], q_value(static_cast<long>(k / 6), static_cast<int>(k % 6))) << "entry " << k;
  EXPECT_EQ(read_status(file), "running");
  H5Fclose(file);

  EXPECT_GE(expect_rows_intact(path), reported) << "floatdyn::read_dataset opens the killed file too";
  EXPECT_EQ(read_string_attribute(path, "/", "status"), "running");
  std::filesystem::remove(path);
}

TEST(ResultFile, KilledRunKeepsEveryFlushedRow) {
  for (const long rows : {10L, 50L, 120L, 333L, 1000L, 2500L}) {
    SCOPED_TRACE("killed after " + std::to_string(rows) + " flushed rows");
    kill_writer_and_check(rows);
  }
}

}  // namespace
}  // namespace floatdyn
