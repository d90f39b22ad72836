// Potential-flow hydrodynamics wired into the coupled system (issue 14): A_inf in the mass matrix, the radiation
// memory as state coordinates of the one residual (or as a convolution over the accepted history), first-order
// excitation from a .3, hydrostatics from the .hst or the members' wetted geometry, hybrid members with drag only.
//
// Independent values:
// - the exact Jacobian against central differences of the residual, with radiation states, hybrid members in
//   waves, both hydrostatics and the convolution;
// - free decays with linear radiation only against the damping ratio that B itself gives the mode at its
//   frequency (models/hydro/frequency_domain_modes.hpp), zeta = phi^T B phi / (2 w phi^T (M + A) phi);
// - RAOs of the time-domain model in small regular waves against the frequency-domain solution
//   (-w^2 (M + A(w)) + i w B(w) + C) x = X(w) solved here, with A and B from the OC4 .1 and X from a .3 that the
//   test writes (the OC4 .3 is not in the tree: validation/data/oc4-wamit/README.md), so this is a consistency
//   check of the time-domain machinery against the frequency domain on the same data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <Eigen/Dense>

#include "models/hydro/excitation_table.hpp"
#include "models/hydro/frequency_domain_modes.hpp"
#include "models/hydro/potential_flow_load.hpp"
#include "src/io/model_reader.hpp"
#include "src/io/wamit_radiation_file.hpp"
#include "src/system/linearisation.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/simulation.hpp"
#include "tests/support/peak_decay.hpp"
#include "tests/support/coupled_jacobian.hpp"
#include "tests/support/input_files.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.80665;
const std::string root = FLOATDYN_SOURCE_DIR;
const std::string wamit = root + "/validation/data/oc4-wamit/";

// The synthetic excitation of the consistency checks, N/m (surge, heave) and N m/m (pitch): smooth in w, of the
// OC4's order of magnitude, with a phase that turns with w. Modes 1, 3, 5 only.
std::complex<double> synthetic_excitation(int mode, double w) {
  const double scale = mode == 1 ? 1.5e6 : mode == 3 ? 4.0e6 : 6.0e7;
  const double lag = mode == 1 ? 0.8 : mode == 3 ? 0.3 : 1.1;
  return scale * (1.0 + 0.5 * std::cos(2.0 * w)) * std::polar(1.0, -lag * w + (mode == 1 ? pi / 2 : 0.0));
}

// A WAMIT .3 of the synthetic excitation at heading 0 (nondimensional: X / (rho g L^m), L = 1), periods
// decreasing down the file, at the frequencies given.
std::string synthetic_three(std::vector<double> omega) {
  std::sort(omega.begin(), omega.end());
  std::string text;
  char row[200];
  for (const double w : omega)
    for (const int mode : {1, 3, 5}) {
      const std::complex<double> x = synthetic_excitation(mode, w) / (rho * g);
      std::snprintf(row, sizeof row, "%.12e 0.0 %d %.12e %.12e %.12e %.12e\n", 2.0 * pi / w, mode, std::abs(x),
                    std::arg(x) * 180.0 / pi, x.real(), x.imag());
      text += row;
    }
  // periods decreasing: the rows were written with w increasing, i.e. PER decreasing. Nothing to reverse.
  return text;
}

// The OC4 deck (validation/cases/oc4-semi.yaml) with platform.potential_flow on every member from the OC4 .1
// and .hst; `extra` adds keys to the potential_flow map ("memory: convolution, ...").
ModelDescription potential_deck(const std::string& extra, const std::vector<std::string>& sets = {}) {
  YamlReader reader = YamlReader::from_file(root + "/validation/cases/oc4-semi.yaml");
  reader.set("platform.potential_flow={wamit_1: '" + wamit + "marin_semi.1', wamit_hst: '" + wamit +
             "marin_semi.hst', all_members: true" + (extra.empty() ? "" : ", " + extra) + "}");
  for (const std::string& s : sets) reader.set(s);
  return read_model(reader);
}

// Linear radiation only: no members (so no drag), the mean buoyancy from V_0 of OC4 (MODEL §6: 13,917 m^3).
ModelDescription without_members(ModelDescription model) {
  model.members.clear();
  model.potential_flow.displaced_volume = 13917.0;
  return model;
}

// The whole system's Jacobian against central differences (tests/support/coupled_jacobian.hpp), except that the
// body rows x radiation columns, exactly zero for c_q and c_a (the body rows depend on the radiation coordinates'
// rates only), are held to the differences' rounding: 1e-3 of the largest entry.
void expect_jacobian_matches(CoupledSystem& p, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& a, double t, const std::string& what) {
  testing::JacobianCheck check;
  check.body_rest_floor = 1e-3;
  check.what = what;
  testing::expect_coupled_jacobian_matches(p, t, q, v, a, check);
}

class PotentialFlowCoupled : public testing::InputFilesTest {
 protected:
  // A synthetic .3 at a grid of frequencies and the given ones, in the scratch folder.
  std::string three(std::vector<double> omega = {}) {
    for (double w = 0.1; w <= 2.0001; w += 0.02) omega.push_back(w);
    std::sort(omega.begin(), omega.end());
    std::vector<double> kept;
    for (const double w : omega)
      if (kept.empty() || w > kept.back() + 1e-9) kept.push_back(w);
    return write("synthetic.3", synthetic_three(kept)).string();
  }
};

TEST_F(PotentialFlowCoupled, JacobianWithRadiationStatesMatchesFiniteDifferences) {
  const std::string x3 = three();
  std::vector<std::string> waves = {"environment.waves={type: regular, height: 4, period: 9, ramp_time: 20}"};
  for (int i = 0; i < 5; ++i) waves.push_back("platform.members[" + std::to_string(i) + "].dlsMax=4");  // fewer strips
  struct Case {
    std::string what, extra;
  };
  for (const Case& cs : {Case{"state space, .hst", "memory: state_space, wamit_3: '" + x3 + "'"},
                         Case{"state space, members' hydrostatics", "memory: state_space, hydrostatics: members, wamit_3: '" + x3 + "'"},
                         Case{"convolution", "memory: convolution, wamit_3: '" + x3 + "'"}}) {
    BuiltModel m = build_model(potential_deck(cs.extra, waves));
    CoupledSystem& p = *m.system;
    Vector6 body;
    body << 1.5, -0.4, 0.3, 0.02, 0.03, -0.01;
    Eigen::VectorXd q = p.initial_state(body);
    const Eigen::Index n = q.size();
    Eigen::VectorXd v = 0.05 * Eigen::VectorXd::Random(n), a = 0.02 * Eigen::VectorXd::Random(n);
    v.head<6>() << 0.4, 0.1, -0.2, 0.01, -0.02, 0.005;
    q.tail(n - 6) = Eigen::VectorXd::Random(n - 6);
    if (p.radiation().states) {
      EXPECT_GT(p.radiation().state_count(), 20) << cs.what;
      EXPECT_EQ(n, 6 + p.radiation().state_count());
    }
    double t = 31.0;
    if (p.radiation().convolution) {  // a history of 30 s accepted, the trial at 31 s
      Eigen::VectorXd vv = v;
      for (double s = 0.0; s <= 30.0; s += 0.1) {
        vv.head<6>() = v.head<6>() * std::sin(0.5 * s);
        p.accept_state(s, q, vv, a);
      }
    }
    expect_jacobian_matches(p, q, v, a, t, cs.what);
  }
}

TEST_F(PotentialFlowCoupled, StaticsHoldTheRadiationStatesAndMatchTheMorisonDecksHeave) {
  // The potential-flow deck floats at the Morison deck's draft: the same members give the mean buoyancy and the
  // .hst the restoring; the radiation states stay at 0.
  BuiltModel pf = build_model(potential_deck("memory: state_space"), SeaCondition::still_water);
  YamlReader reader = YamlReader::from_file(root + "/validation/cases/oc4-semi.yaml");
  BuiltModel morison = build_model(read_model(reader), SeaCondition::still_water);
  const Eigen::VectorXd q = pf.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd q_m = morison.system->solve_equilibrium(Vector6::Zero());
  std::printf("OC4 still-water heave: potential flow (.hst, members' V_0) %.5f m, Morison deck %.5f m\n", q[2], q_m[2]);
  EXPECT_NEAR(q[2], q_m[2], 2e-3);
  EXPECT_EQ(q.tail(q.size() - 6).cwiseAbs().maxCoeff(), 0.0);
  // The mass matrix of the system is M + A_inf.
  const Matrix6 M = platform_mass(*pf.system, q);
  const Matrix6 expected = pf.body->mass_properties().mass_matrix() + *potential_deck("").potential_flow.radiation.added_mass_infinite_frequency;
  EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-8 * expected.cwiseAbs().maxCoeff());  // rounding of sums of 1e10
}

TEST_F(PotentialFlowCoupled, IrregularSeaExcitationIsTheSumOverTheSeasOwnComponents) {
  // JONSWAP, 50 seeded components in 0.03-0.3 Hz: the load PotentialFlowLoad applies at t against the test's own
  // sum r(t) sum_j Re{a_j e^{-i phase_j} X(w_j) e^{i w_j t}} over the components the strips also see, with X the
  // synthetic excitation itself (the .3's grid holds every component frequency).
  const std::string waves =
      "environment.waves={type: irregular, hs: 4, tp: 10, components: 50, f_min: 0.03, f_max: 0.3, seed: 7, ramp_time: 20}";
  BuiltModel probe = build_model(potential_deck("", {waves}));
  std::vector<double> omega;
  for (const WaveComponent& c : probe.sea->waves.components()) omega.push_back(c.omega);
  BuiltModel m = build_model(potential_deck("wamit_3: '" + three(omega) + "'", {waves}));
  const PotentialFlowLoad* load = nullptr;
  for (const auto& l : m.body->loads())
    if (const auto* p = dynamic_cast<const PotentialFlowLoad*>(l.get())) load = p;
  ASSERT_NE(load, nullptr);
  ASSERT_EQ(m.sea->waves.components().size(), 50u);
  for (const double t : {7.0, 35.0, 123.4}) {
    Vector6 expected = Vector6::Zero();
    for (const WaveComponent& c : m.sea->waves.components())
      for (const int mode : {1, 3, 5})
        expected[mode - 1] += (std::polar(c.amplitude, -c.phase) * synthetic_excitation(mode, c.omega) *
                               std::polar(1.0, c.omega * t)).real();
    expected *= m.sea->waves.ramp(t);
    const Vector6 got = load->excitation(t);
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff()) << t;
  }
}

using Decay = testing::PeakDecay;
constexpr auto measure = testing::peak_decay;

// The frequency-domain mode of the built model: its rigid mass, its own linearised restoring at its still-water
// equilibrium (.hst, gravity, mooring), A(w) and B(w) of the .1.
struct Linear {
  Matrix6 M, K;
  Eigen::VectorXd equilibrium;
};
Linear linearised(const ModelDescription& model) {
  BuiltModel still = build_model(model, SeaCondition::still_water);
  Linear l;
  l.equilibrium = still.system->solve_equilibrium(Vector6::Zero());
  l.M = still.body->mass_properties().mass_matrix();
  const Matrix6 K = platform_stiffness(*still.system, l.equilibrium);
  l.K = 0.5 * (K + K.transpose());
  return l;
}

TEST_F(PotentialFlowCoupled, HydrostaticsFromTheHstAndFromTheMembersAgree) {
  // The system's linearised restoring at its equilibrium with hydrostatics: wamit (.hst) and members (wetted
  // geometry at the still-water level): heave and pitch within 1 % (the .hst against strips: 0.01 % and 0.10 %).
  const Linear hst = linearised(potential_deck("memory: none"));
  const Linear members = linearised(potential_deck("memory: none, hydrostatics: members"));
  for (const int i : {2, 3, 4}) {
    std::printf("OC4 potential-flow restoring K_%d%d: .hst %.6g, members %.6g\n", i + 1, i + 1, hst.K(i, i), members.K(i, i));
    EXPECT_NEAR(members.K(i, i) / hst.K(i, i), 1.0, 0.01) << i;
  }
  EXPECT_NEAR(members.equilibrium[2], hst.equilibrium[2], 2e-3);
}

TEST_F(PotentialFlowCoupled, LinearRadiationDecayOfTheCoupledModelHasTheDampingRatioOfB) {
  // Heave and pitch decays of the whole coupled model (quasi-static mooring, .hst, A_inf, the radiation memory as
  // the convolution; no drag) released from the mode's shape, Newmark dt 0.1 s; the damping ratio by the log
  // decrement of the peaks against B's at the mode frequency, and the period against the mode's.
  // Pitch: the coupled mode (surge 11.5 m per rad) radiates almost nothing, zeta 5.9e-6, a near cancellation of
  // 131 B_11 + 23 B_15 + B_55 (the single-DOF pitch has 4.2e-5, test_potential_flow_oc4.cpp), and its decay does
  // not resolve it: over 21 periods, band-passed about the pitch frequency (src/analysis/band_pass.hpp: the
  // release excites the surge mode a little, which carries pitch), it came out -19 % with the kernel over 100 s,
  // -17 % at dt 0.05 s, -96 % with the kernel over 200 s; the kernel's tail at 1e-5 of its peak decides it. So
  // only its period is asserted, over six periods (the ratio printed is not B's).
  // Surge: its period only, with the state-space memory at dt 0.5 s over five periods (measured -0.75 %); B gives it
  // zeta 1.2e-5, which the fit does not resolve at 0.055 rad/s (the decay shows 6.7e-4: kernel_realization.hpp).
  for (const int dof : {0, 2, 4}) {
    ModelDescription model = without_members(
        potential_deck(dof == 0 ? "memory: state_space" : "memory: convolution, convolution: {dt: 0.1}"));
    const Linear lin = linearised(model);
    const FrequencyDomainMode mode = frequency_domain_mode(lin.M, lin.K, model.potential_flow.radiation, dof);
    const double amplitude = dof == 0 ? 5.0 : dof == 2 ? 1.0 : 0.05;
    model.simulation.integrator = "newmark";
    model.simulation.dt = dof == 0 ? 0.5 : 0.1;
    model.simulation.output_dt = model.simulation.dt;
    model.simulation.duration = (dof == 0 ? 5.0 : dof == 2 ? 8.0 : 6.0) * mode.period;
    model.simulation.initial_offset = amplitude * mode.shape;
    RunOptions options;
    options.keep_series = true;
    const RunSummary run = run_simulation(model, options);
    std::vector<double> t = run.series.time, x;
    for (const Vector6& p : run.series.position) x.push_back(p[dof] - lin.equilibrium[dof]);
    const Decay d = measure(t, x);
    std::printf("OC4 coupled linear-radiation decay, DOF %d: B gives zeta %.4g %% at T %.3f s; time domain %.4g %% "
                "(%+.2f %%), T %.3f s\n", dof + 1, 100.0 * mode.damping_ratio, mode.period, 100.0 * d.zeta,
                100.0 * (d.zeta / mode.damping_ratio - 1.0), d.period);
    if (dof == 2) {
      EXPECT_NEAR(d.zeta / mode.damping_ratio, 1.0, 0.05) << dof;
    }
    EXPECT_NEAR(d.period / mode.period, 1.0, 0.01) << dof;
  }
}

TEST_F(PotentialFlowCoupled, RadiationWorkOfAHeaveDecayIsTheEnergyItLoses) {
  // Energy budget (RunOptions::work_budget, src/system/power_outputs.cpp): a heave decay with linear radiation only
  // (convolution, no drag) from 1 m at rest over eight periods, ending near a peak; the memory's work against
  // E(0) - E(end), E = K_33 z^2 / 2 + (M + A(w))_33 z'^2 / 2 (heave is uncoupled here).
  ModelDescription model = without_members(potential_deck("memory: convolution, convolution: {dt: 0.1}"));
  const Linear lin = linearised(model);
  const FrequencyDomainMode mode = frequency_domain_mode(lin.M, lin.K, model.potential_flow.radiation, 2);
  model.simulation.integrator = "newmark";
  model.simulation.dt = 0.1;
  model.simulation.output_dt = 0.1;
  model.simulation.duration = 0.1 * std::round(80.0 * mode.period);  // eight periods, on the output grid
  model.simulation.initial_offset[2] = 1.0;
  RunOptions options;
  options.keep_series = true;
  options.work_budget = true;
  const RunSummary run = run_simulation(model, options);
  ASSERT_TRUE(run.has_work);
  const double z0 = run.series.position.front()[2] - lin.equilibrium[2];
  const double z1 = run.series.position.back()[2] - lin.equilibrium[2], v1 = run.series.velocity.back()[2];
  const double mass = lin.M(2, 2) + added_mass_at(model.potential_flow.radiation, mode.omega)(2, 2);
  const double lost = 0.5 * lin.K(2, 2) * (z0 * z0 - z1 * z1) - 0.5 * mass * v1 * v1;
  std::printf("OC4 heave decay energy: lost %.5g J, radiation work %.5g J (%+.2f %%)\n", lost, run.work.radiation,
              100.0 * (-run.work.radiation / lost - 1.0));
  EXPECT_LT(run.work.radiation, 0.0);
  EXPECT_NEAR(-run.work.radiation / lost, 1.0, 0.05);
}

// x(t) ~ c + Re{X e^{i w t}} + the free modes at their frequencies, least squares over t >= t_start.
std::complex<double> harmonic(const std::vector<double>& t, const std::vector<double>& x, double w,
                              const std::vector<double>& free_modes, double t_start) {
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_start) rows.push_back(k);
  const Eigen::Index columns = 3 + 2 * static_cast<Eigen::Index>(free_modes.size());
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), columns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double s = t[rows[r]];
    const Eigen::Index i = static_cast<Eigen::Index>(r);
    A(i, 0) = std::cos(w * s);
    A(i, 1) = -std::sin(w * s);
    A(i, 2) = 1.0;
    for (std::size_t m = 0; m < free_modes.size(); ++m) {
      A(i, 3 + 2 * static_cast<Eigen::Index>(m)) = std::cos(free_modes[m] * s);
      A(i, 4 + 2 * static_cast<Eigen::Index>(m)) = std::sin(free_modes[m] * s);
    }
    b[i] = x[rows[r]];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  return {c[0], c[1]};
}

// RAOs (surge, heave, pitch) of the time-domain model in small regular waves (H 0.5 m, heading 0) against the
// frequency-domain solution (-w^2 (M + A(w)) + i w B(w) + C) x = X(w), M the rigid mass, C the model's own
// linearised restoring, A and B of the .1, X given. `deck(waves)` is the model for a waves map; no drag.
// Asserted within 2 % of the frequency-domain amplitude away from resonance (periods outside 15 % of the heave and
// pitch periods); the time-domain amplitude by least squares with the three free modes' frequencies beside the
// wave's (their transients from the ramp hardly decay: radiation damps them by 1e-5 ... 6e-4).
void expect_raos_match(const std::function<ModelDescription(const std::string&)>& deck,
                       const std::function<ComplexVector6(double)>& excitation, const std::vector<double>& periods) {
  const ModelDescription base = deck("{type: still}");
  const Linear lin = linearised(base);
  const RadiationCoefficients& c = base.potential_flow.radiation;
  std::vector<double> free_modes;
  std::vector<double> natural(6, 0.0);
  for (const int dof : {0, 2, 4}) {
    const FrequencyDomainMode mode = frequency_domain_mode(lin.M, lin.K, c, dof);
    free_modes.push_back(mode.omega);
    natural[static_cast<std::size_t>(dof)] = mode.period;
  }
  const double amplitude = 0.25;
  for (const double T : periods) {
    const double w = 2.0 * pi / T;
    const Eigen::Matrix<std::complex<double>, 6, 6> Z =
        (-w * w * (lin.M + added_mass_at(c, w)) + lin.K).cast<std::complex<double>>() +
        std::complex<double>(0.0, w) * damping_at(c, w).cast<std::complex<double>>();
    const ComplexVector6 rao = Z.partialPivLu().solve(excitation(w));

    char waves[160];
    std::snprintf(waves, sizeof waves, "{type: regular, height: %.17g, period: %.17g, ramp_time: 60}", 2.0 * amplitude, T);
    ModelDescription model = deck(waves);
    model.simulation.integrator = "newmark";
    model.simulation.dt = std::min(0.1, T / 50.0);
    model.simulation.output_dt = model.simulation.dt;
    const double window = std::max(180.0, 8.0 * T);
    model.simulation.duration = 90.0 + window;
    RunOptions options;
    options.keep_series = true;
    const RunSummary run = run_simulation(model, options);
    for (const int dof : {0, 2, 4}) {
      std::vector<double> x;
      for (const Vector6& p : run.series.position) x.push_back(p[dof]);
      const std::complex<double> td = harmonic(run.series.time, x, w, free_modes, 90.0) / amplitude;
      const std::complex<double> fd = rao[dof];
      const double error = std::abs(td - fd) / std::abs(fd);
      const bool near_resonance = std::abs(T / natural[2] - 1.0) < 0.15 || std::abs(T / natural[4] - 1.0) < 0.15;
      std::printf("OC4 RAO %s at T %.1f s: time domain %.5g (phase %.2f deg), frequency domain %.5g (%.2f deg): "
                  "%.3f %% of |x|%s\n", CoupledSystem::coordinate_label(dof), T, std::abs(td), std::arg(td) * 180 / pi,
                  std::abs(fd), std::arg(fd) * 180 / pi, 100.0 * error, near_resonance ? " (near resonance: printed)" : "");
      if (!near_resonance) {
        EXPECT_LT(error, 0.02) << CoupledSystem::coordinate_label(dof) << " T " << T;
      }
    }
  }
}

TEST_F(PotentialFlowCoupled, RaosOfTheTimeDomainModelAgreeWithTheFrequencyDomainSolution) {
  // The synthetic .3 (this test's own X), the state-space radiation memory. Measured: within 0.8 %.
  const std::vector<double> periods = {5.0, 9.0, 14.0, 21.0};
  std::vector<double> omegas;
  for (const double T : periods) omegas.push_back(2.0 * pi / T);
  const std::string x3 = three(omegas);
  const auto deck = [&](const std::string& waves) {
    return without_members(potential_deck("memory: state_space, wamit_3: '" + x3 + "'", {"environment.waves=" + waves}));
  };
  const auto excitation = [](double w) {
    ComplexVector6 X = ComplexVector6::Zero();
    for (const int mode : {1, 3, 5}) X[mode - 1] = synthetic_excitation(mode, w);
    return X;
  };
  expect_raos_match(deck, excitation, periods);
}

// The OC4 deck in the potential-flow configuration (validation/cases/oc4-semi-potential.yaml) needs the OC4 .3,
// which is not in the tree (validation/data/oc4-wamit/README.md).
const std::string oc4_three = wamit + "marin_semi.3";
const std::string oc4_three_missing =
    "validation/data/oc4-wamit/marin_semi.3 (OpenFAST r-test glue-codes/openfast/5MW_Baseline/HydroData/, about "
    "10 MB) is not in the tree: the fetch tool leaves out files of 4 MiB or more; put it there to run this test";

TEST(Oc4PotentialDeck, WithoutTheOc4ExcitationFileItStopsWithExitTwoNamingIt) {
  if (std::filesystem::exists(oc4_three)) GTEST_SKIP() << "the OC4 .3 is there: the deck runs (the tests below)";
  const std::string deck = root + "/validation/cases/oc4-semi-potential.yaml";
  const std::string m = testing::message_of([&] {
    YamlReader reader = YamlReader::from_file(deck);
    read_model(reader);
  });
  EXPECT_NE(m.find("oc4-semi-potential.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.potential_flow.wamit_3"), std::string::npos) << m;
  EXPECT_NE(m.find("marin_semi.3"), std::string::npos) << m;
  const std::string command = std::string(FLOATDYN_BINARY) + " check '" + deck + "' >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
}

TEST(Oc4PotentialDeck, RaosWithTheOc4ExcitationAgreeWithTheFrequencyDomainSolution) {
  if (!std::filesystem::exists(oc4_three)) GTEST_SKIP() << oc4_three_missing;
  const auto deck = [](const std::string& waves) {
    YamlReader reader = YamlReader::from_file(root + "/validation/cases/oc4-semi-potential.yaml");
    reader.set("environment.waves=" + waves);
    return without_members(read_model(reader));
  };
  const ModelDescription model = deck("{type: still}");
  const auto excitation = [&](double w) { return excitation_at(*model.potential_flow.excitation, w, 0.0); };
  expect_raos_match(deck, excitation, {6.0, 10.0, 14.1, 21.0});
}

TEST_F(PotentialFlowCoupled, EveryIntegratorTakesTheRadiationStatesAndTheConvolution) {
  // 40 s in a 1 m, 9 s regular wave with the synthetic .3, no drag: IDA, CVODE and ESDIRK (rtol 1e-6) against
  // Newmark at dt 0.05 s, with the radiation memory as states and as the convolution (which IDA and CVODE commit at
  // their output instants, 0.1 s apart, Newmark and ESDIRK at every step). Heave and pitch over the last 15 s,
  // relative to their range: measured within 3.0e-4 for both memories and the three; asserted 1e-2.
  const std::string x3 = three({2.0 * pi / 9.0});
  for (const std::string memory : {"state_space", "convolution"}) {
    std::vector<RunSeries> runs;
    for (const std::string integrator : {"newmark", "ida", "cvode", "esdirk"}) {
      ModelDescription model = without_members(potential_deck(
          "memory: " + memory + ", wamit_3: '" + x3 + "', state_space: {tolerance: 0.02}, convolution: {dt: 0.1}",
          {"environment.waves={type: regular, height: 1, period: 9, ramp_time: 20}"}));
      model.simulation.integrator = integrator;
      model.simulation.dt = integrator == "newmark" ? 0.05 : 0.0;
      model.simulation.output_dt = 0.1;
      model.simulation.duration = 40.0;
      model.simulation.ida.rtol = model.simulation.cvode.rtol = model.simulation.esdirk.rtol = 1e-6;
      RunOptions options;
      options.keep_series = true;
      const RunSummary summary = run_simulation(model, options);
      std::printf("  %s %s: %ld steps, %ld residuals, %.2f s\n", memory.c_str(), integrator.c_str(), summary.statistics.steps,
                  summary.statistics.residual_evaluations, summary.wall_time);
      runs.push_back(summary.series);
    }
    for (const int dof : {2, 4}) {
      double range = 0.0, worst_ida = 0.0, worst_cvode = 0.0, worst_esdirk = 0.0;
      for (std::size_t k = 250; k < runs[0].time.size(); ++k) {
        range = std::max(range, std::abs(runs[0].position[k][dof]));
        worst_ida = std::max(worst_ida, std::abs(runs[1].position[k][dof] - runs[0].position[k][dof]));
        worst_cvode = std::max(worst_cvode, std::abs(runs[2].position[k][dof] - runs[0].position[k][dof]));
        worst_esdirk = std::max(worst_esdirk, std::abs(runs[3].position[k][dof] - runs[0].position[k][dof]));
      }
      std::printf("OC4 potential flow, %s, %s: IDA - Newmark %.3g, CVODE - Newmark %.3g, ESDIRK - Newmark %.3g of the "
                  "amplitude\n", memory.c_str(), CoupledSystem::coordinate_label(dof), worst_ida / range,
                  worst_cvode / range, worst_esdirk / range);
      EXPECT_LT(worst_ida / range, 1e-2) << memory << dof;
      EXPECT_LT(worst_cvode / range, 1e-2) << memory << dof;
      EXPECT_LT(worst_esdirk / range, 1e-2) << memory << dof;
    }
  }
}

TEST_F(PotentialFlowCoupled, BadInputNamesTheFileAndTheKey) {
  const std::string x3 = three();
  // A wave heading outside the .3's headings (it has 0 deg only).
  std::string m = testing::message_of([&] {
    build_model(potential_deck("wamit_3: '" + x3 + "'", {"environment.waves={type: regular, height: 2, period: 10, heading: 30}"}));
  });
  EXPECT_NE(m.find("synthetic.3"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a wave heading within the table's headings"), std::string::npos) << m;
  // A wave frequency outside the .3's frequencies (0.1-2 rad/s).
  m = testing::message_of([&] {
    build_model(potential_deck("wamit_3: '" + x3 + "'", {"environment.waves={type: regular, height: 2, period: 2}"}));
  });
  EXPECT_NE(m.find("platform.potential_flow.wamit_3"), std::string::npos) << m;
  EXPECT_NE(m.find("synthetic.3"), std::string::npos) << m;
  // A missing file, an unknown memory, a .1 without infinite-frequency rows.
  m = testing::message_of([&] { potential_deck("wamit_3: '" + (dir_ / "none.3").string() + "'"); });
  EXPECT_NE(m.find("platform.potential_flow.wamit_3"), std::string::npos) << m;
  EXPECT_NE(m.find("not found"), std::string::npos) << m;
  m = testing::message_of([&] { potential_deck("memory: fir"); });
  EXPECT_NE(m.find("platform.potential_flow.memory"), std::string::npos) << m;
  const std::string finite_only = write("finite.1", "10.0 1 1 1.0 0.5\n5.0 1 1 1.0 0.6\n").string();
  m = testing::message_of([&] {
    YamlReader reader = YamlReader::from_file(root + "/validation/cases/oc4-semi.yaml");
    reader.set("platform.potential_flow={wamit_1: '" + finite_only + "', wamit_hst: '" + wamit + "marin_semi.hst'}");
    read_model(reader);
  });
  EXPECT_NE(m.find("platform.potential_flow.wamit_1"), std::string::npos) << m;
  EXPECT_NE(m.find("infinite-frequency"), std::string::npos) << m;
  // hydrostatics: wamit without a .hst.
  m = testing::message_of([&] {
    YamlReader reader = YamlReader::from_file(root + "/validation/cases/oc4-semi.yaml");
    reader.set("platform.potential_flow={wamit_1: '" + wamit + "marin_semi.1'}");
    read_model(reader);
  });
  EXPECT_NE(m.find("platform.potential_flow.wamit_hst"), std::string::npos) << m;
}

}  // namespace
}  // namespace floatdyn
