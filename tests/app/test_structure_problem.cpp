// A beam structure as one SecondOrderProblem (StructureProblem): its Jacobian on the free coordinates
// against central differences; an undamped flexible beam pinned at one end swinging through half a turn
// under gravity conserves its energy under average-acceleration Newmark to second order in h, across the
// re-basings of its rotation vectors (the integrator re-initialised after each); Newmark, HHT-alpha, IDA and
// CVODE agree on the swing, with their work counted (the stiff axial and bending modes of the beam).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "integrators/cvode_integrator.hpp"
#include "integrators/ida_integrator.hpp"
#include "integrators/newmark.hpp"
#include "src/system/structure_problem.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

using testing::central_difference;
using testing::relative_difference;

constexpr double g = 9.80665;
constexpr double length = 2.0;  // m

// A flexible beam (first pinned-free bending mode ~86 rad/s), 8 elements along x from the pin at the
// origin, gravity along -z, section axis 2 along y (bending under gravity about y).
BeamStructure flexible_beam(RayleighCoefficients damping = {0.0, 0.0}) {
  BeamSection s;
  s.axial_stiffness = 1e6;
  s.shear_stiffness_y = s.shear_stiffness_z = 1e6;
  s.torsional_stiffness = 400.0;
  s.bending_stiffness_y = s.bending_stiffness_z = 500.0;
  s.mass_per_length = 1.0;
  s.polar_inertia_per_length = 1e-3;
  s.inertia_y_per_length = s.inertia_z_per_length = 5e-4;
  const int n = 8;
  std::vector<BeamNode> nodes(n + 1);
  std::vector<BeamElementSpec> specs(n);
  for (int i = 0; i <= n; ++i) nodes[static_cast<size_t>(i)].position = Vector3(length * i / n, 0.0, 0.0);
  for (int e = 0; e < n; ++e) specs[static_cast<size_t>(e)] = {e, e + 1, s, Vector3::UnitY(), damping};
  return BeamStructure(std::move(nodes), specs, BeamMassModel::consistent, Vector3(0.0, 0.0, -g));
}

std::vector<bool> pinned_at_origin(const BeamStructure& beam) {
  std::vector<bool> fixed(static_cast<size_t>(beam.coordinates()), false);
  fixed[0] = fixed[1] = fixed[2] = true;
  return fixed;
}

TEST(StructureProblem, JacobianMatchesCentralDifferences) {
  BeamStructure beam = flexible_beam({0.2, 1e-3});
  StructureProblem problem(std::move(beam), pinned_at_origin(flexible_beam()));
  const int n = problem.size();
  ASSERT_EQ(n, 6 * 9 - 3);
  EXPECT_EQ(problem.coordinate_name(0), "node0.rx");
  EXPECT_EQ(problem.coordinate_name(3), "node1.x");
  Eigen::VectorXd q = problem.initial_coordinates(), v(n), a(n);
  for (int i = 0; i < n; ++i) {
    q[i] += 0.05 * std::sin(1.3 * i + 0.4);
    v[i] = 0.7 * std::cos(0.9 * i);
    a[i] = 2.0 * std::sin(0.6 * i + 1.0);
  }
  const double c_q = 1.0, c_v = 500.0, c_a = 2.5e5;
  SparseMatrix J = problem.pattern().make_matrix();
  ASSERT_EQ(problem.jacobian(0.0, q, v, a, c_q, c_v, c_a, J), Status::ok);
  const auto f = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
    Eigen::VectorXd r;
    EXPECT_EQ(problem.residual(0.0, qq, vv, aa, r), Status::ok);
    return r;
  };
  const Eigen::MatrixXd numeric =
      c_q * central_difference([&](const Eigen::VectorXd& x) { return f(x, v, a); }, q) +
      c_v * central_difference([&](const Eigen::VectorXd& x) { return f(q, x, a); }, v) +
      c_a * central_difference([&](const Eigen::VectorXd& x) { return f(q, v, x); }, a, 1e-3);  // affine in a
  EXPECT_LT(relative_difference(Eigen::MatrixXd(J), numeric), 1e-7);
}

// Released from rest horizontal (unstrained: it starts to vibrate as it falls), the beam swings down and up
// the other side, ~180 deg in 1.2 s. Returns max |E(t) - E(0)| over the run / (m g L^2 / 2).
double swing_energy_error(double step, int* rebasings) {
  StructureProblem problem(flexible_beam(), pinned_at_origin(flexible_beam()));
  NewmarkSettings settings;
  settings.step = step;
  settings.newton_tolerance = 1e-12;
  NewmarkIntegrator newmark(problem, settings);
  Eigen::VectorXd q = problem.initial_coordinates();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(problem.size());
  newmark.initialise(0.0, q, v);
  const double e0 = problem.energy(q, v).total();
  const double scale = 1.0 * g * length * length / 2.0;
  double worst = 0.0;
  const double output = 0.02;  // s, the energy sampled and the rotations re-based (past pi / 2) at these
  *rebasings = 0;
  for (int k = 1; k <= 60; ++k) {
    newmark.advance_to(k * output);
    q = newmark.q();
    v = newmark.v();
    worst = std::max(worst, std::abs(problem.energy(q, v).total() - e0) / scale);
    if (problem.rebase_if_beyond(0.5 * std::acos(-1.0), q, v)) {
      newmark.initialise(newmark.time(), q, v);
      ++*rebasings;
    }
  }
  // It has swung past the bottom: the tip is above the pin's level on the far side or near it.
  const Eigen::VectorXd full = problem.full_coordinates(q);
  EXPECT_LT(full[6 * 8], -0.5 * length) << "tip x";
  return worst;
}

TEST(StructureProblem, SwingingBeamConservesEnergyToSecondOrder) {
  std::vector<double> errors;
  int rebasings = 0;
  for (double h : {4e-3, 2e-3}) {
    errors.push_back(swing_energy_error(h, &rebasings));
    std::printf("swinging beam h = %.0e s: max |dE| / (m g L^2 / 2) = %.3e, %d re-basings\n", h, errors.back(), rebasings);
    EXPECT_GE(rebasings, 1);
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("observed order %.3f\n", order);
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.3);
  }
  EXPECT_LT(errors.back(), 1e-4);
}

// The tip position (m) after 0.6 s of the swing (a quarter turn) with the integrator made by make, the
// rotations re-based past pi / 2 at 0.02 s outputs as above.
Vector3 swing_tip(const std::function<std::unique_ptr<TimeIntegrator>(SecondOrderProblem&)>& make, const char* what) {
  StructureProblem problem(flexible_beam(), pinned_at_origin(flexible_beam()));
  const std::unique_ptr<TimeIntegrator> integrator = make(problem);
  Eigen::VectorXd q = problem.initial_coordinates();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(problem.size());
  integrator->initialise(0.0, q, v);
  for (int k = 1; k <= 30; ++k) {
    integrator->advance_to(k * 0.02);
    q = integrator->q();
    v = integrator->v();
    if (problem.rebase_if_beyond(0.5 * std::acos(-1.0), q, v)) integrator->initialise(integrator->time(), q, v);
  }
  const SolverStatistics& s = integrator->statistics();
  std::printf("%-22s steps %6ld, residuals %6ld, Jacobians %5ld, factorisations %5ld, %.3f s\n", what, s.steps,
              s.residual_evaluations, s.jacobian_evaluations, s.factorizations, s.wall_time);
  return problem.full_coordinates(q).segment<3>(6 * 8);
}

TEST(StructureProblem, FourIntegratorsAgreeOnTheSwing) {
  const auto newmark = [](double h) {
    return [h](SecondOrderProblem& p) -> std::unique_ptr<TimeIntegrator> {
      NewmarkSettings s;
      s.step = h;
      return std::make_unique<NewmarkIntegrator>(p, s);
    };
  };
  const Vector3 reference = swing_tip(newmark(2.5e-4), "Newmark h = 2.5e-4 s");
  const Vector3 tip_newmark = swing_tip(newmark(1e-3), "Newmark h = 1e-3 s");
  const Vector3 tip_hht = swing_tip(
      [](SecondOrderProblem& p) -> std::unique_ptr<TimeIntegrator> {
        return std::make_unique<NewmarkIntegrator>(p, NewmarkSettings::hht(-0.05, 1e-3));
      },
      "HHT-alpha -0.05, 1e-3 s");
  const Vector3 tip_ida = swing_tip(
      [](SecondOrderProblem& p) -> std::unique_ptr<TimeIntegrator> {
        IdaSettings s;
        s.rtol = 1e-5;
        s.max_order = 2;
        s.atol_q = {1e-7};
        s.atol_v = {1e-5};
        return std::make_unique<IdaIntegrator>(p, s);
      },
      "IDA rtol 1e-5, BDF <= 2");
  const Vector3 tip_cvode = swing_tip(
      [](SecondOrderProblem& p) -> std::unique_ptr<TimeIntegrator> {
        CvodeSettings s;
        s.rtol = 1e-5;
        s.max_order = 2;
        s.atol_q = {1e-7};
        s.atol_v = {1e-5};
        return std::make_unique<CvodeIntegrator>(p, s);
      },
      "CVODE rtol 1e-5, BDF <= 2");
  EXPECT_LT(reference[2], -1.0);  // swung well down
  // Newmark's and HHT's phase error of the beam's vibration (w h ~ 0.09 for its first bending mode) is
  // ~(w h)^2 / 12 per period; the adaptive ones are held to their tolerances.
  for (const auto& [tip, name] : {std::pair{tip_newmark, "Newmark"}, std::pair{tip_hht, "HHT"},
                                  std::pair{tip_ida, "IDA"}, std::pair{tip_cvode, "CVODE"}}) {
    std::printf("%s: tip differs from the reference by %.3e m\n", name, (tip - reference).norm());
    EXPECT_LT((tip - reference).norm(), 1e-4 * length) << name;
  }
}

}  // namespace
}  // namespace floatdyn
