// Readers of WAMIT outputs: .1 (added mass and damping), .3 (excitation), .hst (hydrostatics).
//
// Independent values: the dimensional coefficients computed by hand from lines of the OC4 DeepCwind files
// (validation/data/oc4-wamit, OpenFAST r-test, ULEN = 1 m as in r-test's HydroDyn input) with WAMIT's
// scaling (User Manual §4.2-4.4), the continuity of A(w) into its zero-frequency limit, and small .3 files
// written here whose dimensional values are known.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "src/io/input_error.hpp"
#include "tests/support/input_files.hpp"
#include "src/io/wamit_excitation_file.hpp"
#include "src/io/wamit_hydrostatics_file.hpp"
#include "src/io/wamit_radiation_file.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string oc4_dir = std::string(FLOATDYN_SOURCE_DIR) + "/validation/data/oc4-wamit/";
constexpr double rho = 1025.0, g = 9.80665;
constexpr double pi = std::numbers::pi;

class WamitFiles : public testing::InputFilesTest {};
using testing::message_of;


}  // namespace

TEST(WamitFile, Oc4RadiationCoefficientsAreDimensionalAsWamitDefinesThem) {
  const RadiationCoefficients c = read_radiation_coefficients(oc4_dir + "marin_semi.1", rho, 1.0);
  ASSERT_EQ(c.omega.size(), 498u);  // 500 period blocks less PER = -1 and PER = 0
  EXPECT_NEAR(c.omega.front(), 2.0 * pi / 628.319, 1e-9);
  for (std::size_t k = 1; k < c.omega.size(); ++k) ASSERT_GT(c.omega[k], c.omega[k - 1]);
  ASSERT_TRUE(c.added_mass_zero_frequency && c.added_mass_infinite_frequency);
  // Line 1: "-0.100000E+01 1 1 8.526887E+03" (k = 3); line 32 "0.000000E+00 5 5 7.035520E+06" (k = 5, L = 1).
  EXPECT_NEAR((*c.added_mass_zero_frequency)(0, 0), rho * 8.526887e3, 1e-9 * rho * 8.526887e3);
  EXPECT_NEAR((*c.added_mass_infinite_frequency)(4, 4), rho * 7.035520e6, 1e-9 * rho * 7.035520e6);
  EXPECT_NEAR((*c.added_mass_infinite_frequency)(2, 2), rho * 1.434026e4, 1e-9 * rho * 1.434026e4);
  // "0.628319E+03 3 3 1.499195E+04 1.805970E+02": B = rho w Bbar at w = 2 pi / 628.319 s.
  EXPECT_NEAR(c.added_mass[0](2, 2), rho * 1.499195e4, 1e-9 * rho * 1.499195e4);
  EXPECT_NEAR(c.damping[0](2, 2), rho * (2.0 * pi / 628.319) * 1.805970e2, 1e-9 * rho * 1.805970e2);
  // Pairs the file leaves out are zero (surge-heave-pitch decouple from sway-roll-yaw).
  EXPECT_EQ(c.added_mass[10](0, 1), 0.0);
  // The lowest frequency (0.01 rad/s) is A(0) to within 0.1 % on the diagonal: the table runs into its limit;
  // except heave, whose A_33 still varies there (2.5 % above the PER = -1 row in 200 m of water).
  for (int i : {0, 1, 3, 4, 5})
    EXPECT_NEAR(c.added_mass[0](i, i), (*c.added_mass_zero_frequency)(i, i), 1e-3 * (*c.added_mass_zero_frequency)(i, i)) << i;
  // The length scale: L = 2 m multiplies A_33 by 8, A_55 by 32, B_15 by 16.
  const RadiationCoefficients c2 = read_radiation_coefficients(oc4_dir + "marin_semi.1", rho, 2.0);
  EXPECT_NEAR(c2.added_mass[50](2, 2), 8.0 * c.added_mass[50](2, 2), 1e-12 * c2.added_mass[50](2, 2));
  EXPECT_NEAR(c2.added_mass[50](4, 4), 32.0 * c.added_mass[50](4, 4), 1e-12 * c2.added_mass[50](4, 4));
  EXPECT_NEAR(c2.damping[50](0, 4), 16.0 * c.damping[50](0, 4), 1e-12 * std::abs(c2.damping[50](0, 4)));
}

TEST(WamitFile, Oc4HydrostaticsAreDimensionalAsWamitDefinesThem) {
  const Matrix6 c = read_wamit_hst(oc4_dir + "marin_semi.hst", rho, g, 1.0);
  // "3 3 3.800615E+02" (m = 2), "4 4 -3.787550E+04" (m = 4), "3 5 -1.533109E-02" (m = 3).
  EXPECT_NEAR(c(2, 2), rho * g * 3.800615e2, 1e-9 * c(2, 2));
  EXPECT_NEAR(c(3, 3), rho * g * -3.787550e4, 1e-9 * std::abs(c(3, 3)));
  EXPECT_NEAR(c(2, 4), rho * g * -1.533109e-2, 1e-9 * std::abs(c(2, 4)));
  EXPECT_EQ(c(0, 0), 0.0);
  const Matrix6 c3 = read_wamit_hst(oc4_dir + "marin_semi.hst", rho, g, 3.0);
  EXPECT_NEAR(c3(2, 2), 9.0 * c(2, 2), 1e-12 * c3(2, 2));
  EXPECT_NEAR(c3(4, 4), 81.0 * c(4, 4), 1e-12 * std::abs(c3(4, 4)));
  EXPECT_NEAR(c3(2, 4), 27.0 * c(2, 4), 1e-12 * std::abs(c3(2, 4)));
}

TEST_F(WamitFiles, HydrostaticsErrorsNameFileAndLine) {
  std::string m = message_of([&] { read_wamit_hst(write("a.hst", "3 3 1.0\n3 3\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("a.hst:2:1: expected 'I J Cbar'"), std::string::npos) << m;
  m = message_of([&] { read_wamit_hst(write("b.hst", "3 7 1.0\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("b.hst:1:3: expected a mode number 1-6"), std::string::npos) << m;
  m = message_of([&] { read_wamit_hst(write("c.hst", "3 3 1.0\n4 4 2.0\n3 3 1.0\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("c.hst:3:1: expected each (I, J) once, got (3, 3) twice (lines 1 and 3)"), std::string::npos) << m;
  m = message_of([&] { read_wamit_hst(write("d.hst", "# nothing\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("d.hst: expected rows 'I J Cbar'"), std::string::npos) << m;
  EXPECT_THROW(read_wamit_hst(oc4_dir + "marin_semi.hst", rho, 0.0, 1.0), std::invalid_argument);
}

// A .3 file of two periods and two headings, written with Mod/Pha consistent with Re/Im.
std::string excitation_row(double per, double beta, int mode, std::complex<double> x) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%14.6E %10.3f %3d %14.6E %14.6E %14.6E %14.6E\n", per, beta, mode, std::abs(x),
                std::arg(x) * 180.0 / pi, x.real(), x.imag());
  return buffer;
}

TEST_F(WamitFiles, ExcitationTableIsDimensionalAscendingAndInterpolated) {
  std::string text = excitation_row(-1.0, 0.0, 3, {380.0, 0.0});  // a limit row: skipped
  // X_bar(per, beta, mode) = (mode + per / 10) e^{i beta / 100} / (1 + beta / 90)
  const auto xbar = [](double per, double beta, int mode) {
    return std::polar((mode + per / 10.0) / (1.0 + beta / 90.0), beta / 100.0);
  };
  for (double per : {20.0, 10.0})
    for (double beta : {0.0, 90.0})
      for (int mode : {1, 3, 5}) text += excitation_row(per, beta, mode, xbar(per, beta, mode));
  const ExcitationTable t = read_wamit_3(write("two.3", text), rho, g, 2.0);
  ASSERT_EQ(t.omega.size(), 2u);
  EXPECT_NEAR(t.omega[0], 2.0 * pi / 20.0, 1e-12);
  EXPECT_NEAR(t.omega[1], 2.0 * pi / 10.0, 1e-12);
  ASSERT_EQ(t.heading.size(), 2u);
  EXPECT_NEAR(t.heading[1], pi / 2.0, 1e-12);
  // X = rho g L^2 Xbar for forces, rho g L^3 Xbar for moments; modes not given are 0.
  const std::complex<double> x1 = t.loads[1][0][0], x5 = t.loads[0][1][4];
  EXPECT_NEAR(std::abs(x1 - rho * g * 4.0 * xbar(20.0, 90.0, 1)), 0.0, 1e-6 * std::abs(x1));
  EXPECT_NEAR(std::abs(x5 - rho * g * 8.0 * xbar(10.0, 0.0, 5)), 0.0, 1e-6 * std::abs(x5));
  EXPECT_EQ(t.loads[0][0][1], std::complex<double>(0.0, 0.0));
  // Bilinear in (w, beta): at the centre of the four table points, their mean.
  const ComplexVector6 centre = excitation_at(t, 0.5 * (t.omega[0] + t.omega[1]), pi / 4.0);
  const std::complex<double> mean = 0.25 * (t.loads[0][0][2] + t.loads[0][1][2] + t.loads[1][0][2] + t.loads[1][1][2]);
  EXPECT_NEAR(std::abs(centre[2] - mean), 0.0, 1e-12 * std::abs(mean));
  EXPECT_THROW(excitation_at(t, 0.9 * t.omega[0], 0.0), std::invalid_argument);
  EXPECT_THROW(excitation_at(t, t.omega[0], -0.1), std::invalid_argument);
}

TEST_F(WamitFiles, ExcitationErrorsNameFileAndLine) {
  const std::string r20 = excitation_row(20.0, 0.0, 1, {1.0, 2.0}), r10 = excitation_row(10.0, 0.0, 1, {1.0, 2.0});
  std::string m = message_of([&] { read_wamit_3(write("a.3", r20 + "10.0 0.0 1 1.0 2.0 3.0\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("a.3:2:1: expected 'PER BETA I Mod Pha Re Im'"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("b.3", r10 + r20), rho, g, 1.0); });
  EXPECT_NE(m.find("b.3:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("expected periods decreasing down the file (frequencies increasing), got PER = 20 s"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("c.3", excitation_row(20.0, 90.0, 1, {1.0, 0.0}) + r20), rho, g, 1.0); });
  EXPECT_NE(m.find("c.3:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("expected headings ascending inside a period, got BETA = 0 deg after 90 deg"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("d.3", r20 + excitation_row(20.0, 90.0, 1, {1.0, 0.0}) + r10), rho, g, 1.0); });
  EXPECT_NE(m.find("d.3:3:2: expected the same headings at every period as at PER = 20 s (2 headings from line 1), got 1"),
            std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("e.3", "20.0 0.0 3 1.0 90.0 1.0 0.0\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("e.3:1:12: expected Mod e^{i Pha} to agree with Re + i Im"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("f.3", r20 + r20), rho, g, 1.0); });
  EXPECT_NE(m.find("expected each mode once per period and heading, got mode 1 twice (lines 1 and 2)"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("g.3", "20.0 0.0 8 1.0 0.0 1.0 0.0\n"), rho, g, 1.0); });
  EXPECT_NE(m.find("g.3:1:10: expected a mode number 1-6"), std::string::npos) << m;
  m = message_of([&] { read_wamit_3(write("h.3", excitation_row(-1.0, 0.0, 3, {1.0, 0.0})), rho, g, 1.0); });
  EXPECT_NE(m.find("h.3: expected rows 'PER BETA I Mod Pha Re Im'"), std::string::npos) << m;
  // A wave heading outside the table's headings.
  const ExcitationTable t = read_wamit_3(write("i.3", r20 + excitation_row(20.0, 45.0, 1, {1.0, 0.0})), rho, g, 1.0);
  m = message_of([&] { require_heading_in_table(t, 60.0 * pi / 180.0, "i.3"); });
  EXPECT_NE(m.find("i.3: expected a wave heading within the table's headings [0, 45] deg, got 60 deg"), std::string::npos) << m;
  EXPECT_NO_THROW(require_heading_in_table(t, 30.0 * pi / 180.0, "i.3"));
}

}  // namespace floatdyn
