// Elevation-record file reader, and the record it reads turned into a wave field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "models/waves/elevation_record.hpp"
#include "models/waves/wave_field.hpp"
#include "src/io/elevation_file.hpp"
#include "src/io/input_error.hpp"
#include "tests/support/input_files.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

class ElevationFile : public testing::InputFilesTest {};
using testing::message_of;

}  // namespace

TEST_F(ElevationFile, ReadsTheRecordAndItsWavesReproduceIt) {
  std::ostringstream text;
  text << "# wave probe at the origin\n# t (s)   eta (m)\n";
  std::vector<double> eta;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.05 * k;
    eta.push_back(0.03 * std::cos(2.0 * std::numbers::pi * 0.8 * t) + 0.01 * std::sin(5.1 * t + 0.2));
    text.precision(17);
    text << t << "\t" << eta.back() << (k == 10 ? "   # a comment after data\n" : "\n");
    if (k == 20) text << "\n";
  }
  const ElevationRecord r = read_elevation_file(write("probe.txt", text.str()));
  ASSERT_EQ(r.time.size(), 300u);
  EXPECT_EQ(r.elevation[123], eta[123]);
  double mean = 0.0;
  for (double e : eta) mean += e / 300.0;
  WaveSettings s;
  s.depth = 1.7;
  const WaveField field(s, components_from_record(r.time, r.elevation, s.depth, s.g, 0.0, 0.0));
  for (std::size_t k = 0; k < 300; k += 13) EXPECT_NEAR(field.elevation(0.0, 0.0, r.time[k]), eta[k] - mean, 1e-14);
}

TEST_F(ElevationFile, ErrorsNameFileAndLine) {
  std::string m = message_of([&] { read_elevation_file(write("a.txt", "0.0 0.1\n0.1 0.2 0.3\n")); });
  EXPECT_NE(m.find("a.txt:2:1: expected two numbers 't eta'"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("b.txt", "0.0 0.1\n# c\n0.1 abc\n")); });
  EXPECT_NE(m.find("b.txt:3:5: expected two numbers 't eta'"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("c.txt", "0.0 0.1\n0.1 0.2\n0.1 0.3\n")); });
  EXPECT_NE(m.find("c.txt:3:1: expected times that increase from row to row, got 0.1 s after 0.1 s"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("d.txt", "0.0 0.1\n0.1 0.2\n0.25 0.3\n0.3 0.0\n0.4 0.1\n")); });
  EXPECT_NE(m.find("d.txt:3:1: expected uniformly sampled times (dt = 0.1 s"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("e.txt", "0.0 0.1\n")); });
  EXPECT_NE(m.find("e.txt: expected at least two samples"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("f.txt", "0.0 0.1\n0.1 nan\n")); });
  EXPECT_NE(m.find("f.txt:2:5: expected a finite number"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file(write("g.txt", "0.0 0.1\n+-0.1 0.2\n")); });
  EXPECT_NE(m.find("g.txt:2:1: expected two numbers"), std::string::npos) << m;
  m = message_of([&] { read_elevation_file((dir_ / "none.txt").string()); });
  EXPECT_NE(m.find("none.txt: cannot open the file"), std::string::npos) << m;
}

}  // namespace floatdyn
