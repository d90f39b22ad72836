// Compiled once so that the interface headers are checked on their own.
#include "integrators/problem.hpp"
#include "integrators/time_integrator.hpp"
