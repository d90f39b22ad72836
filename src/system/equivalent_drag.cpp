#include "src/system/equivalent_drag.hpp"

#include <cmath>

#include "src/system/model_builder.hpp"

namespace floatdyn {

namespace {

Current profile_of(const ModelDescription& model, double speed) {
  const CurrentDescription& c = model.environment.current;
  if (c.type == "uniform") return Current::uniform(speed, c.heading);
  const double exponent = c.type == "power_law" ? c.exponent : 1.0 / 7.0;
  return Current::power_law(speed, c.heading, model.environment.depth, exponent);
}

}  // namespace

EquivalentDrag equivalent_drag(const ModelDescription& model, double current_speed) {
  EquivalentDrag out;
  out.current = current_speed;
  const double rho = model.environment.rho;
  const double heading = model.environment.current.heading;
  const Vector3 along(std::cos(heading), std::sin(heading), 0.0);
  const Current current = profile_of(model, current_speed);

  BuiltModel still = build_model(model, SeaCondition::still_water);
  const Vector6 q = still.system->solve_equilibrium(Vector6::Zero()).head<6>();
  const BodyMotion<double> rest = BodyMotion<double>::from_coordinates(q, Vector6::Zero(), Vector6::Zero());

  // S and C_d^D from the wetted strips: area D L_w |e x c| normal to the current.
  double weighted_cd = 0.0;
  for (const Strip& s : still.hydrodynamics->strips()) {
    const StripLoad<double> load = still.hydrodynamics->strip_load(s, 0.0, rest);
    if (!load.wet) continue;
    const double wetted_length = s.length * load.wetted_volume / s.volume;
    const double area = s.diameter * wetted_length * rest.direction(s.axis).cross(along).norm();
    out.projected_area += area;
    weighted_cd += s.drag * area;
  }
  out.platform_cd = out.projected_area > 0.0 ? weighted_cd / out.projected_area : 0.0;

  // F_D,lines over the elements of each line on its catenary.
  for (const AttachedLine& attached : build_dynamic_lines(model)) {
    const DynamicLine& line = attached.line.line;
    const Vector3 fairlead = rest.point_position(attached.fairlead);
    const Eigen::VectorXd x = line.initial_positions(fairlead, rho, model.environment.g);
    for (int e = 0; e < line.elements(); ++e) {
      const Vector3 a = line.node_position(e, x, fairlead), b = line.node_position(e + 1, x, fairlead);
      const double U = current.velocity<double>(std::min(0.5 * (a.z() + b.z()), 0.0)).norm();
      const LineType& type = line.element_type(e);
      out.line_force += 0.5 * rho * type.drag_normal * U * U * type.diameter * std::abs(b.z() - a.z());
    }
  }
  const double dynamic_pressure = 0.5 * rho * current_speed * current_speed;
  out.mooring_cd = out.projected_area > 0.0 && dynamic_pressure > 0.0
                       ? out.line_force / (dynamic_pressure * out.projected_area)
                       : 0.0;
  out.quasi_static_cd = out.platform_cd + out.mooring_cd;
  return out;
}

}  // namespace floatdyn
