// Makes the time integrator a model file asks for (simulation.integrator and its settings).
#pragma once

#include <memory>
#include <vector>

#include "integrators/time_integrator.hpp"
#include "src/io/model_description.hpp"

namespace floatdyn {

// `angle` marks the coordinates that are angles (rad); the others are lengths (m). The adaptive integrators'
// absolute tolerances are rtol times the length or angle scale (per second for the rates).
std::unique_ptr<TimeIntegrator> make_integrator(const SimulationDescription& simulation, SecondOrderProblem& problem,
                                                const std::vector<bool>& angle);

}  // namespace floatdyn
