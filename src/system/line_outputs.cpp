#include "src/system/line_outputs.hpp"

#include <cmath>

namespace floatdyn {

std::vector<std::string> line_names(const BuiltModel& model) {
  std::vector<std::string> out;
  if (model.mooring)
    for (const MooredLine& l : model.mooring->lines()) out.push_back(l.line.name());
  const LineAssembly& lines = model.system->lines();
  for (int k = 0; k < lines.count(); ++k) out.push_back(lines.name(k));
  return out;
}

std::vector<LineOutput> line_outputs(BuiltModel& model, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     const Eigen::VectorXd& a, bool details) {
  std::vector<LineOutput> out;
  if (model.mooring) {
    const BodyMotion<double> rest = BodyMotion<double>::from_coordinates(q.head<6>(), Vector6::Zero(), Vector6::Zero());
    const std::vector<CatenarySolution> states = model.mooring->line_states(rest);
    for (size_t i = 0; i < states.size(); ++i) {
      LineOutput o;
      o.name = model.mooring->lines()[i].line.name();
      o.fairlead_tension = std::hypot(states[i].fairlead_h, states[i].fairlead_v);
      o.anchor_tension = std::hypot(states[i].anchor_h, states[i].anchor_v);
      o.seabed_length = states[i].seabed_length;
      out.push_back(std::move(o));
    }
  }
  CoupledSystem& system = *model.system;
  LineAssembly& lines = system.lines();
  if (lines.count() == 0) return out;
  if (system.evaluate_lines(t, q, v, a) != Status::ok)
    throw std::runtime_error("mooring outputs: the lines cannot be evaluated at t = " + std::to_string(t) + " s: " +
                             system.last_error());
  std::vector<Vector3> fairleads;
  for (int k = 0; k < lines.count(); ++k) fairleads.push_back(system.fairlead_motion(k, q, v, a).position);
  const std::vector<LineOutput> dynamic = dynamic_line_outputs(lines, q, fairleads, details);
  out.insert(out.end(), dynamic.begin(), dynamic.end());
  return out;
}

std::vector<LineOutput> dynamic_line_outputs(const LineAssembly& lines, const Eigen::VectorXd& q,
                                             const std::vector<Vector3>& fairleads, bool details) {
  std::vector<LineOutput> out;
  for (int k = 0; k < lines.count(); ++k) {
    const DynamicLine& line = lines.line(k);
    const LineEvaluation& ev = lines.evaluation(k);
    const Vector3& fairlead = fairleads[static_cast<size_t>(k)];
    LineOutput o;
    o.name = lines.name(k);
    o.fairlead_tension = ev.fairlead_tension();
    o.anchor_tension = ev.anchor_tension();
    o.nodes_in_contact = line.nodes_in_contact(lines.part(q, k), fairlead);
    o.seabed_length = line.seabed_length(lines.part(q, k), fairlead);
    if (details) {
      o.element_tension = ev.tension;
      for (int i = 0; i < line.nodes(); ++i) o.nodes.push_back(line.node_position(i, lines.part(q, k), fairlead));
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace floatdyn
