// Turns a ModelDescription into physics components and the coupled problem the integrators solve.
#pragma once

#include <memory>

#include "models/hydro/member_loads.hpp"
#include "models/mooring/quasi_static_mooring.hpp"
#include "models/structure/rigid_body.hpp"
#include "models/waves/sea_state.hpp"
#include "src/io/model_description.hpp"
#include "src/system/coupled_system.hpp"

namespace floatdyn {

enum class SeaCondition {
  as_described,  // waves and current of the model file
  still_water,   // the same current, no waves (static equilibrium)
};

struct BuiltModel {
  std::shared_ptr<const SeaState> sea;
  std::shared_ptr<RigidBody> body;
  const MemberLoads* hydrodynamics = nullptr;      // owned by body
  const QuasiStaticMooring* mooring = nullptr;     // owned by body; null without quasi-static lines
                                                   // (dynamic lines are in system->lines())
  std::unique_ptr<CoupledSystem> system;
};

// Weight per unit length in water of a line type (N/m): (m - rho pi d^2 / 4) g.
double submerged_weight(const LineTypeDescription& type, double rho, double g);

// Throws InputError (file and key path of the description) for a model the physics cannot take, such as a
// line that no catenary equilibrium allows at the platform's rest position.
BuiltModel build_model(const ModelDescription& model, SeaCondition condition = SeaCondition::as_described);
// The model's sea alone (InputError for bad waves), for runs that model no platform (prescribed motion).
std::shared_ptr<const SeaState> build_sea(const ModelDescription& model, SeaCondition condition);

// The model's mooring lines as dynamic lines (mooring.model dynamic), each with its fairlead body point.
std::vector<AttachedLine> build_dynamic_lines(const ModelDescription& model);

}  // namespace floatdyn
