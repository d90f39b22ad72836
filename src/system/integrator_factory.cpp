#include "src/system/integrator_factory.hpp"

#include <stdexcept>

#include "integrators/cvode_integrator.hpp"
#include "integrators/esdirk_integrator.hpp"
#include "integrators/ida_integrator.hpp"
#include "integrators/newmark.hpp"

namespace floatdyn {

namespace {

// The settings every adaptive integrator has: tolerances with their units, the step limits, Newton's fraction.
template <class Settings>
void set_tolerances(const AdaptiveDescription& a, double first_step, const std::vector<bool>& angle, Settings& out) {
  out.rtol = a.rtol;
  out.atol_q.resize(angle.size());
  out.atol_v.resize(angle.size());
  for (size_t i = 0; i < angle.size(); ++i) {
    out.atol_q[i] = a.rtol * (angle[i] ? a.angle_scale : a.length_scale);
    out.atol_v[i] = out.atol_q[i];  // per second
  }
  out.max_step = a.max_step;
  out.initial_step = first_step;
  if (a.nonlinear_convergence > 0.0) out.nonlinear_convergence = a.nonlinear_convergence;
}

// IDA and CVODE: the tolerances and the BDF order limit.
template <class Settings>
void set_adaptive(const AdaptiveDescription& a, double first_step, const std::vector<bool>& angle, Settings& out) {
  set_tolerances(a, first_step, angle, out);
  out.max_order = a.max_order;
}

}  // namespace

std::unique_ptr<TimeIntegrator> make_integrator(const SimulationDescription& s, SecondOrderProblem& problem,
                                                const std::vector<bool>& angle) {
  const DirectSolverChoice direct = s.direct_solver == "klu" ? DirectSolverChoice::klu : DirectSolverChoice::automatic;
  if (s.integrator == "ida") {
    IdaSettings settings;
    set_adaptive(s.ida, s.dt, angle, settings);
    settings.linear_solver = s.ida.linear_solver == "full" ? IdaLinearSolver::full : IdaLinearSolver::reduced;
    settings.jacobian_cj_change = s.ida.jacobian_cj_change;
    settings.direct_solver = direct;
    return std::make_unique<IdaIntegrator>(problem, settings);
  }
  if (s.integrator == "cvode") {
    CvodeSettings settings;
    set_adaptive(s.cvode, s.dt, angle, settings);
    settings.carry_acceleration_rate = s.cvode.carry_acceleration_rate;
    settings.extrapolate_acceleration_guess = s.cvode.extrapolate_acceleration_guess;
    settings.direct_solver = direct;
    return std::make_unique<CvodeIntegrator>(problem, settings);
  }
  if (s.integrator == "esdirk") {
    EsdirkSettings settings;
    set_tolerances(s.esdirk, s.dt, angle, settings);
    settings.method = s.esdirk.method;
    settings.direct_solver = direct;
    return std::make_unique<EsdirkIntegrator>(problem, settings);
  }
  NewmarkSettings settings;
  if (s.integrator == "hht") {
    settings = NewmarkSettings::hht(s.newmark.alpha, s.dt);
  } else if (s.integrator == "newmark") {
    settings.step = s.dt;
    settings.beta = s.newmark.beta;
    settings.gamma = s.newmark.gamma;
  } else {
    throw std::invalid_argument("unknown integrator " + s.integrator);
  }
  settings.newton_tolerance = s.newmark.newton_tolerance;
  settings.max_newton_iterations = s.newmark.max_newton_iterations;
  settings.reuse_jacobian = s.newmark.jacobian_reuse;
  settings.jacobian_max_rate = s.newmark.jacobian_max_rate;
  settings.jacobian_max_age = s.newmark.jacobian_max_age;
  settings.carry_newton_rate = s.newmark.carry_newton_rate;
  settings.direct_solver = direct;
  return std::make_unique<NewmarkIntegrator>(problem, settings);
}

}  // namespace floatdyn
