// First-order wave excitation from a potential-flow table, for regular and seeded irregular seas.
//
// Independent values: the wave field's own elevation. In WAMIT's convention a real X is a load in phase
// with the elevation at the reference point (a long wave's heave load, rho g A_wp eta) and X = i w D is D
// times the elevation's rate; so for such tables the load must be X eta(x0, y0, t), or D d eta / dt, with
// eta from WaveField (its own sum over the same components), at any reference point, through the ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "models/hydro/wave_excitation.hpp"
#include "models/waves/wave_spectrum.hpp"
#include "models/waves/wave_synthesis.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// A table on 0.1 .. 5 rad/s, headings given, with load(w, heading) for each DOF.
template <class Load>
ExcitationTable table_of(const std::vector<double>& headings, Load load) {
  ExcitationTable t;
  for (int k = 0; k <= 490; ++k) t.omega.push_back(0.1 + 0.01 * k);
  t.heading = headings;
  for (double b : headings) {
    t.loads.emplace_back();
    for (double w : t.omega) t.loads.back().push_back(load(w, b));
  }
  return t;
}

WaveField jonswap_sea(double heading) {
  WaveSettings s;
  s.depth = 200.0;
  s.ramp_time = 20.0;
  SynthesisSettings synthesis;
  synthesis.count = 200;
  synthesis.seed = 7;
  synthesis.heading = heading;
  return WaveField(s, synthesize(WaveSpectrum::jonswap(6.0, 10.0, 3.3), synthesis, s.depth, s.g));
}

}  // namespace

TEST(WaveExcitation, RealLoadIsInPhaseWithTheElevationOfAnIrregularSea) {
  const double c33 = 3.8e6;  // N/m, a waterplane's rho g A_wp
  const ExcitationTable t = table_of({0.0}, [c33](double, double) {
    ComplexVector6 x = ComplexVector6::Zero();
    x[2] = c33;
    return x;
  });
  const WaveField sea = jonswap_sea(0.0);
  const double x0 = 5.0, y0 = -3.0;
  const WaveExcitation excitation(t, sea, x0, y0);
  EXPECT_EQ(excitation.component_count(), 200u);
  for (double time : {0.0, 3.3, 12.0, 47.5, 300.25}) {
    const Vector6 f = excitation.force(time);
    EXPECT_NEAR(f[2], c33 * sea.elevation(x0, y0, time), 1e-9 * c33 * 6.0) << "t = " << time;
    EXPECT_EQ(f[0], 0.0);
  }
}

TEST(WaveExcitation, ImaginaryLoadFollowsTheElevationRate) {
  // X_1 = i w D: F_1 = D d eta/dt at the reference point (central difference of eta, h = 1e-4 s).
  const double d = 2.0e7;  // kg m
  const ExcitationTable t = table_of({0.0}, [d](double w, double) {
    ComplexVector6 x = ComplexVector6::Zero();
    x[0] = std::complex<double>(0.0, w * d);
    return x;
  });
  const WaveField sea = jonswap_sea(0.0);
  const WaveExcitation excitation(t, sea, 12.0, 0.0);
  for (double time : {25.0, 61.7, 140.0}) {
    const double h = 1e-4;
    const double rate = (sea.elevation(12.0, 0.0, time + h) - sea.elevation(12.0, 0.0, time - h)) / (2.0 * h);
    EXPECT_NEAR(excitation.force(time)[0], d * rate, 1e-6 * d * 6.0) << "t = " << time;
  }
}

TEST(WaveExcitation, RegularWaveAtAnInterpolatedHeading) {
  // X = C (1 + b / (pi/2)) at headings 0 and 90 deg: at 30 deg the table gives 4/3 C, in phase with eta.
  const double c = 1.0e6;
  const ExcitationTable t = table_of({0.0, pi / 2.0}, [c](double, double b) {
    ComplexVector6 x = ComplexVector6::Zero();
    x[4] = c * (1.0 + b / (pi / 2.0));
    return x;
  });
  WaveSettings s;
  s.depth = 200.0;
  const WaveField wave = WaveField::regular(s, 4.0, 12.0, pi / 6.0, 0.4);
  const WaveExcitation excitation(t, wave, -10.0, 20.0);
  for (double time : {0.0, 2.0, 7.1})
    EXPECT_NEAR(excitation.force(time)[4], 4.0 / 3.0 * c * wave.elevation(-10.0, 20.0, time), 1e-9 * c) << time;
  // A heading or a frequency outside the table.
  EXPECT_THROW(WaveExcitation(t, WaveField::regular(s, 4.0, 12.0, -0.2), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(WaveExcitation(t, WaveField::regular(s, 4.0, 100.0, 0.0), 0.0, 0.0), std::invalid_argument);
}

}  // namespace floatdyn
