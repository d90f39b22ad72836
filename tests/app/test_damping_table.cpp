// Radiation-coefficient readers: the plain f-B table and the WAMIT .1 format (src/io/wamit_radiation_file.hpp).
//
// validation/data/analytic_radiation.1 was written from these dimensional functions (rho = 1025 kg/m^3,
// ULEN = 2 m, f0 = 0.15 Hz, 7 significant digits), nondimensionalised as the WAMIT manual defines:
//     B_ij(f) = c_ij f^2 exp(-f / f0),   A_ij(f) = a_ij (1 + 0.2 exp(-f / f0)),
//     (a, c) = (8e4, 2e5) for (1,1), (2e5, 5e5) for (3,3), (9e7, 3e8) for (5,5), (-1e6, -4e6) for (1,5), (5,1);
// zero-frequency rows (PER = -1) hold 1.2 a, infinite-frequency rows (PER = 0) hold a. Periods 20 to 3 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "models/hydro/radiation_damping.hpp"
#include "src/io/damping_table.hpp"
#include "src/io/wamit_radiation_file.hpp"
#include "src/io/input_error.hpp"
#include "tests/support/input_files.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string wamit_file = std::string(FLOATDYN_SOURCE_DIR) + "/validation/data/analytic_radiation.1";

struct Coefficients {
  double a, c;
};
const std::map<std::pair<int, int>, Coefficients> analytic = {
    {{1, 1}, {8e4, 2e5}}, {{3, 3}, {2e5, 5e5}}, {{5, 5}, {9e7, 3e8}}, {{1, 5}, {-1e6, -4e6}}, {{5, 1}, {-1e6, -4e6}}};
constexpr double f0 = 0.15;

class DampingFiles : public testing::InputFilesTest {};
using testing::message_of;


}  // namespace

TEST_F(DampingFiles, PlainTable) {
  const std::string path = write("surge.txt", "# surge damping of the model\n# f (Hz)  B (kg/s)\n0.2 1.0\n\n0.4 3.0  # peak\n0.6 2.0\n");
  const DampingTable t = read_damping_table(path);
  ASSERT_EQ(t.frequency.size(), 3u);
  EXPECT_EQ(t.frequency[1], 0.4);
  EXPECT_EQ(t.damping[2], 2.0);
  EXPECT_NEAR(band_average(t.frequency, t.damping, 0.3, 0.5), 2.625, 1e-14);  // 0.1 ((2 + 3)/2 + (3 + 2.5)/2) / 0.2
}

TEST_F(DampingFiles, PlainTableErrorsNameFileAndLine) {
  std::string m = message_of([&] { read_damping_table(write("a.txt", "0.1 1\n0.2 x\n")); });
  EXPECT_NE(m.find("a.txt:2:5: expected two numbers 'f B'"), std::string::npos) << m;
  EXPECT_NE(m.find("got 'x'"), std::string::npos) << m;
  m = message_of([&] { read_damping_table(write("b.txt", "0.1 1\n0.3 2 5\n")); });
  EXPECT_NE(m.find("b.txt:2:1: expected two numbers"), std::string::npos) << m;
  m = message_of([&] { read_damping_table(write("c.txt", "0.1 1\n0.3 2\n0.2 2\n")); });
  EXPECT_NE(m.find("c.txt:3:1: expected frequencies in ascending order, got 0.2 Hz after 0.3 Hz"), std::string::npos) << m;
  m = message_of([&] { read_damping_table(write("d.txt", "0.1 1\n0.3 -2\n")); });
  EXPECT_NE(m.find("d.txt:2:5: expected a finite damping >= 0"), std::string::npos) << m;
  m = message_of([&] { read_damping_table(write("e.txt", "# nothing\n0.1 1\n")); });
  EXPECT_NE(m.find("e.txt: expected at least two rows"), std::string::npos) << m;
  m = message_of([&] { read_damping_table((dir_ / "missing.txt").string()); });
  EXPECT_NE(m.find("missing.txt: cannot open"), std::string::npos) << m;
}

TEST(WamitFile, DimensionalCoefficientsOfTheAnalyticFile) {
  const auto data = read_wamit_1(wamit_file, 1025.0, 2.0);
  ASSERT_EQ(data.size(), analytic.size());
  for (const auto& [pair, c] : analytic) {
    const RadiationSeries& s = data.at(pair);
    ASSERT_EQ(s.frequency.size(), 10u) << pair.first << pair.second;
    EXPECT_NEAR(s.frequency.front(), 1.0 / 20.0, 1e-15);
    EXPECT_NEAR(s.frequency.back(), 1.0 / 3.0, 1e-15);
    for (std::size_t k = 0; k < s.frequency.size(); ++k) {
      const double f = s.frequency[k];
      if (k > 0) {
        EXPECT_GT(f, s.frequency[k - 1]);
      }
      const double b = c.c * f * f * std::exp(-f / f0), a = c.a * (1.0 + 0.2 * std::exp(-f / f0));
      EXPECT_NEAR(s.damping[k], b, 1e-6 * std::abs(b)) << pair.first << pair.second << " f = " << f;  // 7 digits
      EXPECT_NEAR(s.added_mass[k], a, 1e-6 * std::abs(a)) << pair.first << pair.second << " f = " << f;
    }
    ASSERT_TRUE(s.added_mass_zero_frequency.has_value());
    ASSERT_TRUE(s.added_mass_infinite_frequency.has_value());
    EXPECT_NEAR(*s.added_mass_zero_frequency, 1.2 * c.a, 1e-6 * std::abs(c.a));
    EXPECT_NEAR(*s.added_mass_infinite_frequency, c.a, 1e-6 * std::abs(c.a));
  }
  // The band average of the surge damping over [0.1, 0.25] Hz against the analytic integral, within the
  // interpolation error of the table (h <= 0.083 Hz, |B''| <= 2 c there: h^2 2 c / 8).
  const RadiationSeries& surge = data.at({1, 1});
  const auto primitive = [](double x) { return -2e5 * f0 * std::exp(-x / f0) * (x * x + 2.0 * f0 * x + 2.0 * f0 * f0); };
  const double exact = (primitive(0.25) - primitive(0.1)) / 0.15;
  EXPECT_NEAR(band_average(surge.frequency, surge.damping, 0.1, 0.25), exact, 0.083 * 0.083 * 2.0 * 2e5 / 8.0);
  // A length scale of 1 m scales B_11 by 1/8, B_55 by 1/32, B_15 by 1/16.
  const auto unit = read_wamit_1(wamit_file, 1025.0, 1.0);
  EXPECT_NEAR(unit.at({1, 1}).damping[3] * 8.0, data.at({1, 1}).damping[3], 1e-12 * data.at({1, 1}).damping[3]);
  EXPECT_NEAR(unit.at({5, 5}).damping[3] * 32.0, data.at({5, 5}).damping[3], 1e-12 * data.at({5, 5}).damping[3]);
  EXPECT_NEAR(unit.at({1, 5}).added_mass[3] * 16.0, data.at({1, 5}).added_mass[3], 1e-12 * 1e6);
}

TEST_F(DampingFiles, WamitErrorsNameFileLineAndWhatWasExpected) {
  std::string m = message_of([&] { read_wamit_1(write("a.1", "10.0 1 1 2.0 3.0\n8.0 1 1 2.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("a.1:2:1: expected 'PER I J Abar Bbar'"), std::string::npos) << m;
  EXPECT_NE(m.find("got 4 numbers"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("b.1", "10.0 1 7 2.0 3.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("b.1:1:8: expected a mode number 1-6"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("c.1", "10.0 1 1.5 2.0 3.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("c.1:1:8: expected a mode number 1-6"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("d.1", "10.0 1 1 2.0 3.0D-01\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("d.1:1:14: expected 'PER I J Abar Bbar'"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("e.1", "10.0 1 1 2.0 3.0\n10.0 3 3 2.0 3.0\n10.0 1 1 2.0 3.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("e.1:3:1: expected each (I, J) once per period"), std::string::npos) << m;
  EXPECT_NE(m.find("lines 1 and 3"), std::string::npos) << m;
  // A period coming back (frequencies not increasing down the file) and a pair missing at one period.
  m = message_of([&] { read_wamit_1(write("h.1", "10.0 1 1 2.0 3.0\n8.0 1 1 2.0 3.0\n10.0 1 1 2.0 3.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("h.1:3:1: expected periods decreasing down the file (frequencies increasing), got PER = 10 s after "
                   "the block of PER = 8 s (line 2)"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("i.1", "10.0 1 1 2.0 3.0\n10.0 3 3 2.0 3.0\n8.0 1 1 2.0 3.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("i.1:3:1: expected every (I, J) of the file at every period, got no (3, 3) in the block of PER = 8 s"),
            std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("f.1", "0.0 1 1 2.0\n0.0 1 1 2.0\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("f.1:2:1: expected each (I, J) once per period, got a second PER = 0 row"), std::string::npos) << m;
  m = message_of([&] { read_wamit_1(write("g.1", "\n"), 1025.0, 1.0); });
  EXPECT_NE(m.find("g.1: expected rows 'PER I J Abar Bbar'"), std::string::npos) << m;
  EXPECT_THROW(read_wamit_1(wamit_file, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(read_wamit_1(wamit_file, 1025.0, -1.0), std::invalid_argument);
}

}  // namespace floatdyn
