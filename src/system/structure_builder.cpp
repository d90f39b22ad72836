#include "src/system/structure_builder.hpp"

#include <cmath>
#include <stdexcept>

#include "src/io/input_error.hpp"

namespace floatdyn {

BeamSection section_of(const StructureSectionDescription& s, int k, int n) {
  if (!s.tube) return s.resultants;
  const double f = (k + 0.5) / n;  // midpoint of the sub-element, as a fraction from the first node
  const double D = s.D_a + f * (s.D_b - s.D_a);
  const double t = s.t_a + f * (s.t_b - s.t_a);
  return tubular_section(s.E, s.G, s.rho, D, t);
}

// The Morison coefficients of sub-element k of n of a submerged element: a tube's outer diameter at its midpoint
// (as its section), or the element's D.
LineType submerged_coefficients(const StructureElementDescription& el, const StructureSectionDescription& s, int k) {
  LineType c;
  c.diameter = s.tube ? s.D_a + (k + 0.5) / el.divisions * (s.D_b - s.D_a) : el.D;
  c.added_mass_normal = el.Ca;
  c.added_mass_tangential = el.CaAx;
  c.drag_normal = el.Cd;
  c.drag_tangential = el.CdAx;
  return c;
}

ClampedStructure build_structure(const ModelDescription& model) {
  const StructureDescription& d = model.structure;
  std::vector<BeamNode> nodes;
  std::vector<std::string> names;
  for (const StructureNodeDescription& n : d.nodes) {
    BeamNode node;
    node.position = n.position;
    nodes.push_back(node);
    names.push_back(n.name);
  }
  std::vector<BeamElementSpec> specs;
  std::vector<size_t> element_of;  // description element of each beam element, for messages
  std::vector<SubmergedElement> submerged;
  for (size_t e = 0; e < d.elements.size(); ++e) {
    const StructureElementDescription& el = d.elements[e];
    const Vector3 a = d.nodes[static_cast<size_t>(el.node_a_index)].position;
    const Vector3 b = d.nodes[static_cast<size_t>(el.node_b_index)].position;
    const Vector3 chord = (b - a).normalized();
    // Section axis 2: world y made normal to the chord, or world x for an element along y.
    const Vector3 axis_2 = std::abs(chord.y()) > 0.9 ? Vector3::UnitX() : Vector3::UnitY();
    const StructureSectionDescription& section = d.sections[static_cast<size_t>(el.section_index)];
    int previous = el.node_a_index;
    for (int k = 0; k < el.divisions; ++k) {
      int next = el.node_b_index;
      if (k + 1 < el.divisions) {
        BeamNode node;
        node.position = a + (b - a) * (static_cast<double>(k + 1) / el.divisions);
        nodes.push_back(node);
        names.push_back(el.name + "." + std::to_string(k + 1));
        next = static_cast<int>(nodes.size()) - 1;
      }
      BeamElementSpec spec;
      spec.node_a = previous;
      spec.node_b = next;
      spec.section = section_of(d.sections[static_cast<size_t>(el.section_index)], k, el.divisions);
      spec.section_axis_2 = axis_2;
      spec.damping = {d.alpha, d.beta};
      if (el.submerged)
        submerged.push_back({static_cast<int>(specs.size()), submerged_coefficients(el, section, k), el.surface_piercing});
      specs.push_back(spec);
      element_of.push_back(e);
      previous = next;
    }
  }
  std::vector<BeamSpringSpec> springs;
  for (const StructureSpringDescription& k : d.springs) {
    BeamSpringSpec spec;
    spec.node_a = k.node_a_index;  // -1: the ground
    spec.node_b = k.node_b_index;
    spec.stiffness = k.stiffness;
    spec.damping = k.damping;
    springs.push_back(spec);
  }
  const BeamMassModel mass = d.mass == "consistent" ? BeamMassModel::consistent : BeamMassModel::lumped;
  std::optional<BeamStructure> structure;
  try {
    for (size_t k = 0; k < specs.size(); ++k) {
      const std::string path = "structure.elements[" + std::to_string(element_of[k]) + "]";
      try {
        check_beam_section(specs[k].section, "section " + d.elements[element_of[k]].section);
      } catch (const std::invalid_argument& e) {
        throw InputError(model.source_of(path + ".section"), path + ".section", e.what());
      }
    }
    structure.emplace(std::move(nodes), specs, mass, Vector3(0.0, 0.0, -model.environment.g), springs);
  } catch (const std::invalid_argument& e) {
    throw InputError(model.source_of("structure.elements"), "structure.elements", e.what());
  }
  for (const StructurePointMassDescription& p : d.point_masses) {
    BeamPointMass point;
    point.node = p.node_index;
    point.mass = p.mass;
    point.offset = p.offset;
    point.inertia = p.inertia;  // body axes = the node frame at rest
    structure->add_point_mass(point);
  }
  StructureHydrodynamics hydrodynamics(*structure, std::move(submerged));
  return {std::move(*structure), d.clamp_index, std::move(names), std::move(hydrodynamics)};
}

}  // namespace floatdyn
