// Makes the time integrator a model file asks for (simulation.integrator and its settings).
#pragma once

#include <memory>

#include "integrators/time_integrator.hpp"
#include "src/io/model_description.hpp"

namespace floatdyn {

std::unique_ptr<TimeIntegrator> make_integrator(const SimulationDescription& simulation,
                                                SecondOrderProblem& problem);

}  // namespace floatdyn
