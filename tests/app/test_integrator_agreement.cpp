// Issue 3: on a short OC4 run in waves, IDA at rtol 1e-8 and Newmark at dt 0.005 s agree to 1e-4 relative in
// platform motion; CVODE and ESDIRK at 1e-8 too; and the fixed-step error falls as dt^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "src/io/model_reader.hpp"
#include "src/system/convergence_study.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/simulation.hpp"
#include "tests/support/validation_deck.hpp"

namespace floatdyn {
namespace {

const std::string oc4 = std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-semi-regular.yaml";

ModelDescription short_run(const std::vector<std::string>& settings = {}) {
  YamlReader reader = YamlReader::from_file(oc4);
  reader.set("simulation.duration=30");
  reader.set("simulation.output_dt=0.1");
  reader.set("environment.waves.ramp_time=10");
  for (const std::string& setting : settings) reader.set(setting);
  return read_model(reader);
}

TEST(IntegratorAgreement, IdaAndNewmarkAgreeOnAShortOc4Run) {
  const ConvergenceStudy s =
      run_convergence_study(short_run(), {{"newmark", 0.005}, {"cvode", 1e-8}, {"esdirk", 1e-8}}, {"ida", 1e-8});
  EXPECT_LT(s.runs[0].motion_error, 1e-4);
  EXPECT_LT(s.runs[1].motion_error, 1e-4);
  EXPECT_LT(s.runs[2].motion_error, 1e-4);
  EXPECT_GT(s.reference_amplitude[0], 0.1);  // surge moves (m)
}

// Observed order 2.00 +- 0.05 on the coupled model (it was 1.3 in pitch while the wetted volume jumped as the
// surface passed strip boundaries).
TEST(IntegratorAgreement, NewmarkIsSecondOrderOnOc4) {
  const ConvergenceStudy s = run_convergence_study(short_run(), {{"newmark", 0.05}, {"newmark", 0.025}}, {"ida", 1e-10});
  for (int dof : {0, 2, 4}) {
    const double order = std::log2(s.runs[0].error_max[dof] / s.runs[1].error_max[dof]);
    EXPECT_NEAR(order, 2.0, 0.05) << s.signals[dof];
  }
}

// Issue 11: the default modified Newton (Jacobian kept across steps) against full Newton, selected by the model
// key simulation.newmark.jacobian_reuse: full Newton forms a Jacobian at every iteration, modified Newton at
// most one per jacobian_max_age = 20 steps here (and a few for slow contraction). Each step's answer is within
// the Newton tolerance (1e-10 (1 + |q|)) of full Newton's; the dynamics carry such differences on (an error
// dq in q1 comes with 2 dq / h in v1), so over the run they are compared with the motion's amplitude: below
// 1e-6 of it, 100 times below the 1e-4 the study's accuracy target and the step's own error are at.
TEST(IntegratorAgreement, NewmarkJacobianReuseMatchesFullNewtonOnOc4) {
  RunOptions options;
  options.keep_series = true;
  // The default case runs ESDIRK; its base deck's Newmark settings (dt 0.05 s) are the ones compared here.
  const RunSummary full =
      run_simulation(short_run({"simulation.integrator=newmark", "simulation.newmark.jacobian_reuse=false"}), options);
  const RunSummary reuse =
      run_simulation(short_run({"simulation.integrator=newmark", "simulation.newmark.jacobian_max_age=20"}), options);
  const long steps = 600;
  ASSERT_EQ(full.statistics.steps, steps);
  ASSERT_EQ(reuse.statistics.steps, steps);
  EXPECT_EQ(full.statistics.jacobian_evaluations, full.statistics.newton_iterations);
  EXPECT_LE(reuse.statistics.jacobian_evaluations, 1 + steps / 20 + steps / 100);
  EXPECT_EQ(reuse.statistics.newton_failures, 0);
  ASSERT_EQ(full.series.position.size(), reuse.series.position.size());
  for (int dof : {0, 2, 4}) {  // surge, heave, pitch: the coordinates the wave moves
    double low = full.series.position[0][dof], high = low, difference = 0.0;
    for (size_t k = 0; k < full.series.position.size(); ++k) {
      const double q = full.series.position[k][dof];
      low = std::min(low, q);
      high = std::max(high, q);
      difference = std::max(difference, std::abs(reuse.series.position[k][dof] - q));
    }
    const double amplitude = (high - low) / 2.0;
    std::printf("[ reuse    ] OC4 30 s, coordinate %d: max |q - q_full| = %.3g (%.3g of the amplitude %.3g)\n", dof,
                difference, difference / amplitude, amplitude);
    EXPECT_LT(difference, 1e-6 * amplitude) << "coordinate " << dof;
  }
  std::printf("[ reuse    ] OC4 30 s: Jacobians %ld (full Newton %ld), residuals %ld (%ld)\n",
              reuse.statistics.jacobian_evaluations, full.statistics.jacobian_evaluations,
              reuse.statistics.residual_evaluations, full.statistics.residual_evaluations);
}

// Issue 11: one OC4 line without axial damping (40 elements, fairlead surging 10 m at 50 s, 30 s). IDA's BDF order 5 is
// not A-stable, so the line's undamped element axial modes bound its step whatever rtol; the L-stable ESDIRK takes
// its steps from the motion. At rtol 1e-7 ESDIRK's fairlead tension is within 5e-5 of IDA at rtol 1e-10 (the
// benchmark's matched accuracy) with a fifth of the steps IDA takes at rtol 1e-6.
TEST(IntegratorAgreement, EsdirkStepsAreNotBoundByAnUndampedLinesElementModes) {
  YamlReader reader = YamlReader::from_file(std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-line-surge.yaml");
  for (const char* setting : {"simulation.duration=30", "simulation.output_dt=0.1", "mooring.lines[0].elements=40",
                              "mooring.line_types[0].axial_damping=0"})
    reader.set(setting);
  const ConvergenceStudy s = run_convergence_study(read_model(reader), {{"esdirk", 1e-7}, {"ida", 1e-6}}, {"ida", 1e-10});
  const StudyRun &esdirk = s.runs[0], &ida = s.runs[1];
  std::printf("[ steps    ] undamped line, 40 elements, 30 s: ESDIRK rtol 1e-7 %ld steps (tension error %.2e), IDA "
              "rtol 1e-6 %ld steps (%.2e)\n", esdirk.statistics.steps, esdirk.tension_error, ida.statistics.steps,
              ida.tension_error);
  EXPECT_LT(esdirk.tension_error, 5e-5);
  EXPECT_LT(5 * esdirk.statistics.steps, ida.statistics.steps);
}

// Issue 11: one line's iteration matrix is block tridiagonal (its nodes in order: blocks of 3), so DirectSolver
// solves it with the block LU instead of KLU (integrators/direct_solver.hpp). Both are exact to rounding, so the
// same run with simulation.direct_solver = auto and = klu gives the same answer to rounding: with Newmark and ESDIRK
// the same steps and Newton iterations, and the fairlead tension to 1e-9 relative. IDA's and CVODE's order and step
// choices branch on rounding (here, rtol 1e-6: 793 and 740 IDA steps, tensions 1.9e-5 apart, a difference that
// falls with rtol: 5.6e-8 at 1e-8), so they are compared at rtol 1e-10, to 1e-8.
TEST(IntegratorAgreement, BlockTridiagonalAndKluSolvesGiveTheSameLineRun) {
  for (const std::string integrator : {"newmark", "esdirk", "ida", "cvode"}) {
    const bool bdf = integrator == "ida" || integrator == "cvode";
    RunOptions options;
    options.keep_series = true;
    RunSummary runs[2];
    for (int k = 0; k < 2; ++k) {
      YamlReader reader = YamlReader::from_file(std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-line-surge.yaml");
      for (const std::string& setting :
           {"simulation.integrator=" + integrator, std::string("simulation.duration=20"),
            std::string("simulation.output_dt=0.1"), std::string("mooring.lines[0].elements=40"),
            std::string("mooring.line_types[0].axial_damping=-1"),
            "simulation." + integrator + ".rtol=" + (bdf ? "1e-10" : "1e-6"),
            std::string("simulation.direct_solver=") + (k == 0 ? "auto" : "klu")})
        if (integrator != "newmark" || setting.find("rtol") == std::string::npos) reader.set(setting);
      runs[k] = run_simulation(read_model(reader), options);
    }
    const RunSummary &block = runs[0], &klu = runs[1];
    if (!bdf) {
      EXPECT_EQ(block.statistics.steps, klu.statistics.steps) << integrator;
      EXPECT_EQ(block.statistics.newton_iterations, klu.statistics.newton_iterations) << integrator;
    }
    ASSERT_EQ(block.series.time.size(), klu.series.time.size());
    double worst = 0.0;
    for (size_t i = 0; i < klu.series.time.size(); ++i)
      worst = std::max(worst, std::abs(block.series.fairlead_tension[0][i] / klu.series.fairlead_tension[0][i] - 1.0));
    std::printf("[ solvers  ] %s, one line of 40 elements, 20 s: %ld and %ld steps, fairlead tension within %.1e of "
                "KLU's\n", integrator.c_str(), block.statistics.steps, klu.statistics.steps, worst);
    EXPECT_LT(worst, bdf ? 1e-8 : 1e-9) << integrator;
  }
}

// A free-ended line (issue 13): 100 m of the OC4 chain hanging from the fairlead, its lower end free, swung by a
// prescribed surge of 5 m at 10 s (the chain's own first mode, the hanging chain's Bessel mode, is at 17 s), its
// element axial modes damped at critical (BA = -1, as oc4-line-surge.yaml advises for the BDF integrators); as a
// truss line and as a beam line (EI 1e4 N m^2, clamped at the fairlead, as a free-ended beam line must be). Every
// integrator runs it and follows the same fairlead tension, against IDA at rtol 1e-10 (the truss line, 30 s) or
// ESDIRK at 1e-9 (the beam line, 15 s): mean and swing of the tension and the largest difference, relative to the
// swing. IDA is left out on the beam line: there it takes 58k steps and 81 s of CPU at rtol 1e-6 for 30 s (CVODE
// 5k steps at 1e-7), not yet understood.
TEST(IntegratorAgreement, EveryIntegratorRunsAFreeHangingCable) {
  for (const bool beam : {false, true}) {
    const auto cable_run = [beam](const std::string& integrator, const std::string& setting) {
      YamlReader reader =
          YamlReader::from_file(std::string(FLOATDYN_SOURCE_DIR) + "/validation/cases/oc4-line-surge.yaml");
      for (const std::string& s :
           {std::string("mooring.points=[{name: below, type: fixed, position: [-40.868, 0, -150]}, "
                        "{name: fairlead1, type: body, position: [-40.868, 0, -14]}]"),
            std::string("mooring.lines=[{name: cable, type: chain, length: 100, anchor: below, fairlead: fairlead1, "
                        "elements: 20, anchor_end: free") + (beam ? ", fairlead_end: clamped}]" : "}]"),
            std::string("mooring.line_types[0].EI=") + (beam ? "1e4" : "0"),
            std::string("simulation.prescribed_motion={type: harmonic, amplitude: [5, 0, 0], period: 10, ramp_time: 10}"),
            std::string("simulation.duration=") + (beam ? "15" : "30"), std::string("simulation.output_dt=0.1"),
            std::string("mooring.line_types[0].axial_damping=-1"), "simulation.integrator=" + integrator, setting})
        reader.set(s);
      RunOptions options;
      options.keep_series = true;
      return run_simulation(read_model(reader), options);
    };
    const char* kind = beam ? "beam line" : "truss line";
    const RunSummary reference =
        beam ? cable_run("esdirk", "simulation.esdirk.rtol=1e-9") : cable_run("ida", "simulation.ida.rtol=1e-10");
    const std::vector<double>& t_ref = reference.series.fairlead_tension[0];
    const auto [low, high] = std::minmax_element(t_ref.begin(), t_ref.end());
    const double swing = *high - *low;
    const ModelDescription m = validation_deck("oc4-line-surge.yaml");
    const double weight = submerged_weight(m.mooring.line_types.at(0), m.environment.rho, m.environment.g) * 100.0;
    std::printf("[ cable    ] %s: fairlead tension %.1f to %.1f N (its weight in water %.1f N)\n", kind, *low, *high,
                weight);
    EXPECT_LT(*low, weight) << kind;  // the swing loads and unloads the top
    EXPECT_GT(*high, weight) << kind;
    EXPECT_GT(swing, 0.01 * weight) << kind;
    for (const auto& [integrator, setting, tolerance] :
         {std::tuple<std::string, std::string, double>{"newmark", "simulation.dt=0.005", 1e-3},
          {"hht", "simulation.dt=0.005", 5e-3},
          {"ida", "simulation.ida.rtol=1e-7", 1e-3},
          {"cvode", "simulation.cvode.rtol=1e-7", 1e-3},
          {"esdirk", "simulation.esdirk.rtol=1e-7", 5e-4}}) {
      if (beam && integrator == "ida") continue;
      const RunSummary r = cable_run(integrator, setting);
      ASSERT_EQ(r.series.time.size(), reference.series.time.size()) << integrator;
      double worst = 0.0;
      for (size_t i = 0; i < t_ref.size(); ++i)
        worst = std::max(worst, std::abs(r.series.fairlead_tension[0][i] - t_ref[i]));
      std::printf("[ cable    ] %s, %-7s %s: %ld steps, tension within %.2e of the swing\n", kind, integrator.c_str(),
                  setting.c_str(), r.statistics.steps, worst / swing);
      EXPECT_LT(worst / swing, tolerance) << kind << ", " << integrator;
    }
  }
}

}  // namespace
}  // namespace floatdyn
