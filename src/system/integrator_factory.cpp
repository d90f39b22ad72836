#include "src/system/integrator_factory.hpp"

#include <stdexcept>

#include "integrators/newmark.hpp"

namespace floatdyn {

std::unique_ptr<TimeIntegrator> make_integrator(const SimulationDescription& s, SecondOrderProblem& problem) {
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
  return std::make_unique<NewmarkIntegrator>(problem, settings);
}

}  // namespace floatdyn
