#include "src/io/structure_reader.hpp"

#include <algorithm>
#include <sstream>

#include "src/io/model_reader.hpp"

namespace floatdyn {

namespace {

constexpr int max_divisions = 1000;
constexpr double max_structure_mass = 1e10;  // kg, as a rigid mass
constexpr double max_spring_gap = 1e-6;      // m: the two nodes of a spring coincide (spring_element.hpp)
constexpr double max_spring_coefficient = 1e15;  // SI, as platform.linear

template <class Item>
int index_of(const std::vector<Item>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class Item>
std::string names(const std::vector<Item>& items) {
  std::string out;
  for (const Item& i : items) out += (out.empty() ? "" : ", ") + i.name;
  return out.empty() ? "none" : out;
}

// A tube dimension: one number for the whole element, or [at node a, at node b] (a linear taper).
void read_taper(const InputNode& node, const std::string& key, const std::string& what, double& a, double& b) {
  if (node.is_sequence(key)) {
    const std::vector<double> v = node.positives(key, what);
    if (v.size() != 2) node.fail(key, "expected one number or [first node, second node] (" + what + ")");
    a = v[0];
    b = v[1];
  } else {
    a = b = node.positive(key, what);
  }
}

// An element's hydrodynamic keys: Cd or Ca make it a submerged element (structure_hydrodynamics.hpp); CdAx, CaAx
// and (for a resultant section) D go with them.
void read_submerged(const InputNode& n, StructureElementDescription& d) {
  d.submerged = n.has("Cd") || n.has("Ca");
  if (!d.submerged) {
    for (const char* key : {"CdAx", "CaAx", "D"})
      if (n.has(key))
        n.fail(key, "expected it only on a submerged element, one with Cd or Ca (its normal drag and added mass)");
    return;
  }
  d.Cd = n.non_negative("Cd", 0.0, "normal drag coefficient, on the projected area D L");
  d.Ca = n.non_negative("Ca", 0.0, "normal added-mass coefficient");
  d.CdAx = n.non_negative("CdAx", 0.0, "axial drag coefficient, on the surface area pi D L");
  d.CaAx = n.non_negative("CaAx", 0.0, "axial added-mass coefficient");
  if (n.has("D")) d.D = n.positive("D", "hydrodynamic diameter, m");
}

// A submerged element: its hydrodynamic diameter (a resultant section's D, a tube's own). One with both nodes below
// the still-water level by at least its radius is taken as fully submerged; any other (across the surface, near it,
// or above it in a crest's reach) is surface-piercing: cut at the instantaneous surface, as the platform's strips.
void require_submerged_geometry(const InputNode& n, StructureElementDescription& d, const StructureDescription& s) {
  if (!d.submerged) return;
  const StructureSectionDescription& section = s.sections[static_cast<size_t>(d.section_index)];
  if (section.tube && d.D > 0.0)
    n.fail("D", "expected no D on an element of a tube section: the tube's outer diameter is the element's");
  if (!section.tube && !(d.D > 0.0))
    n.fail("D", "expected the hydrodynamic diameter D (m) of a submerged element of a resultant section");
  const double radius_a = 0.5 * (section.tube ? section.D_a : d.D), radius_b = 0.5 * (section.tube ? section.D_b : d.D);
  const double z_a = s.nodes[static_cast<size_t>(d.node_a_index)].position.z();
  const double z_b = s.nodes[static_cast<size_t>(d.node_b_index)].position.z();
  d.surface_piercing = z_a > -radius_a || z_b > -radius_b;
}

// A node below the still-water level carries only submerged elements: the others have no hydrodynamic loads.
void require_wet_nodes_on_submerged_elements(const std::vector<InputNode>& nodes, const StructureDescription& s) {
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    if (s.nodes[i].position.z() >= 0.0) continue;
    const int index = static_cast<int>(i);
    for (const StructureElementDescription& e : s.elements)
      if ((e.node_a_index == index || e.node_b_index == index) && !e.submerged)
        nodes[i].fail("position", "expected a node above the still-water level (z >= 0), or only submerged "
                                  "elements (with Cd or Ca) on it: element \"" + e.name + "\" carries no "
                                  "hydrodynamic loads");
  }
}

StructureSectionDescription read_section(const InputNode& node) {
  StructureSectionDescription s;
  s.name = node.text("name");
  if (node.has("D")) {
    s.tube = true;
    read_taper(node, "D", "outer diameter, m", s.D_a, s.D_b);
    read_taper(node, "t", "wall thickness, m", s.t_a, s.t_b);
    if (s.t_a > s.D_a / 2.0 || s.t_b > s.D_b / 2.0) node.fail("t", "expected a wall thickness t <= D / 2");
    s.E = node.positive("E", "Young's modulus, Pa");
    s.G = node.positive("G", "shear modulus, Pa");
    s.rho = node.positive("rho", "density, kg/m^3");
  } else {
    BeamSection& r = s.resultants;
    r.axial_stiffness = node.positive("EA", "axial stiffness EA, N");
    r.bending_stiffness_y = node.positive("EIy", "bending stiffness about section axis 2, N m^2");
    r.bending_stiffness_z = node.positive("EIz", "bending stiffness about section axis 3, N m^2");
    r.torsional_stiffness = node.positive("GJ", "torsional stiffness, N m^2");
    r.shear_stiffness_y = r.shear_stiffness_z = node.positive("GA", r.axial_stiffness, "shear stiffness, N");
    r.mass_per_length = node.positive("mass_per_length", "mass per length, kg/m");
    // A homogeneous section has rho I = m I / A = m EI / EA.
    const double m_over_ea = r.mass_per_length / r.axial_stiffness;
    r.inertia_y_per_length = node.non_negative("rotary_inertia_y", m_over_ea * r.bending_stiffness_y,
                                               "rotary inertia per length about axis 2, kg m");
    r.inertia_z_per_length = node.non_negative("rotary_inertia_z", m_over_ea * r.bending_stiffness_z,
                                               "rotary inertia per length about axis 3, kg m");
    r.polar_inertia_per_length =
        node.non_negative("polar_inertia", r.inertia_y_per_length + r.inertia_z_per_length,
                          "polar rotary inertia per length, kg m");
  }
  node.reject_unknown_keys();
  return s;
}

// A spring's K or C: six numbers (a diagonal) or six rows of six, symmetric (zero when absent).
Matrix6 spring_matrix(const InputNode& node, const std::string& key, const std::string& what) {
  if (!node.has(key)) return Matrix6::Zero();
  Matrix6 m = Matrix6::Zero();
  const std::vector<InputNode> items = node.sequence(key);
  if (items.size() == 6 && !items[0].is_sequence()) {
    const std::vector<double> d = node.numbers(key, 6);
    for (int i = 0; i < 6; ++i) m(i, i) = d[static_cast<size_t>(i)];
  } else {
    m = matrix6_of(node, key);
  }
  if (!(m.cwiseAbs().maxCoeff() <= max_spring_coefficient))
    node.fail(key, "expected finite entries of magnitude up to 1e15 (" + what + ")");
  if (!((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * m.cwiseAbs().maxCoeff()))
    node.fail(key, "expected a symmetric matrix (" + what + ")");
  if ((m.diagonal().array() < 0.0).any()) node.fail(key, "expected no negative diagonal entry (" + what + ")");
  return m;
}

// {name, nodes: [a, b]} between two coincident nodes, or {name, node: b} from node b to the ground; K and C.
StructureSpringDescription read_spring(const InputNode& n, const StructureDescription& s) {
  StructureSpringDescription d;
  d.name = n.text("name");
  if (n.has("nodes") == n.has("node"))
    n.fail("nodes", "expected either nodes: [first, second] (a spring between two nodes) or node: <name> (a spring "
                    "from the node to the ground)");
  const auto resolve = [&](const std::string& key, const std::string& name) {
    const int index = index_of(s.nodes, name);
    if (index < 0) n.fail(key, "unknown node \"" + name + "\" (defined: " + names(s.nodes) + ")");
    return index;
  };
  if (n.has("nodes")) {
    const std::vector<InputNode> ends = n.sequence("nodes");
    if (ends.size() != 2) n.fail("nodes", "expected two node names [first, second]");
    d.node_a = ends[0].as_text();
    d.node_b = ends[1].as_text();
    d.node_a_index = resolve("nodes[0]", d.node_a);
    d.node_b_index = resolve("nodes[1]", d.node_b);
    if (d.node_a_index == d.node_b_index) n.fail("nodes", "expected two different nodes");
    const double gap = (s.nodes[static_cast<size_t>(d.node_a_index)].position -
                        s.nodes[static_cast<size_t>(d.node_b_index)].position).norm();
    if (gap > max_spring_gap)
      n.fail("nodes", "expected two nodes at the same position (a spring's force acts at its nodes; join distinct "
                      "points by an element), got " + std::to_string(gap) + " m apart");
  } else {
    d.node_b = n.text("node");
    d.node_b_index = resolve("node", d.node_b);
  }
  d.stiffness = spring_matrix(n, "stiffness", "K: N/m, N/rad, N m/m, N m/rad");
  d.damping = spring_matrix(n, "damping", "C: N s/m, N s/rad, N m s/m, N m s/rad");
  if (d.stiffness.isZero() && d.damping.isZero()) n.fail("stiffness", "expected a stiffness or a damping matrix");
  n.reject_unknown_keys();
  return d;
}

// Every node is reached from the clamped one through the elements and the springs between two nodes (else a part
// would float free).
void require_connected(const InputNode& section, const StructureDescription& s) {
  std::vector<bool> reached(s.nodes.size(), false);
  std::vector<int> todo{s.clamp_index};
  reached[static_cast<size_t>(s.clamp_index)] = true;
  while (!todo.empty()) {
    const int n = todo.back();
    todo.pop_back();
    const auto follow = [&](int a, int b) {  // a ground spring (a = -1) joins nothing
      const int other = a == n ? b : b == n ? a : -1;
      if (other >= 0 && !reached[static_cast<size_t>(other)]) {
        reached[static_cast<size_t>(other)] = true;
        todo.push_back(other);
      }
    };
    for (const StructureElementDescription& e : s.elements) follow(e.node_a_index, e.node_b_index);
    for (const StructureSpringDescription& k : s.springs) follow(k.node_a_index, k.node_b_index);
  }
  const std::vector<InputNode> nodes = section.sequence("nodes");
  for (size_t i = 0; i < s.nodes.size(); ++i)
    if (!reached[i])
      nodes[i].fail("name", "expected node \"" + s.nodes[i].name + "\" to be joined by elements (or springs) to the clamped node \"" +
                                s.clamp_node + "\"");
}

}  // namespace

StructureDescription read_structure(const InputNode& node) {
  StructureDescription s;
  s.enabled = true;
  s.mass = node.choice("mass", {"lumped", "consistent"}, "lumped");
  if (const auto damping = node.optional_child("damping")) {
    s.alpha = damping->non_negative("alpha", 0.0, "mass-proportional damping, 1/s");
    s.beta = damping->non_negative("beta", 0.0, "stiffness-proportional damping, s");
    damping->reject_unknown_keys();
  }
  const std::vector<InputNode> nodes = node.sequence("nodes");
  for (const InputNode& n : nodes) {
    StructureNodeDescription d;
    d.name = n.text("name");
    d.position = n.vector3("position");
    n.reject_unknown_keys();
    if (index_of(s.nodes, d.name) >= 0) n.fail("name", "expected a unique node name");
    s.nodes.push_back(d);
  }
  for (const InputNode& n : node.sequence("sections")) {
    StructureSectionDescription d = read_section(n);
    if (index_of(s.sections, d.name) >= 0) n.fail("name", "expected a unique section name");
    s.sections.push_back(d);
  }
  for (const InputNode& n : node.sequence("elements")) {
    StructureElementDescription d;
    d.name = n.text("name");
    const std::vector<InputNode> ends = n.sequence("nodes");
    if (ends.size() != 2) n.fail("nodes", "expected two node names [first, second]");
    d.node_a = ends[0].as_text();
    d.node_b = ends[1].as_text();
    d.section = n.text("section");
    d.divisions = n.integer("divisions", 1);
    if (d.divisions < 1 || d.divisions > max_divisions)
      n.fail("divisions", "expected 1 to 1000 beam elements, got " + std::to_string(d.divisions));
    read_submerged(n, d);
    n.reject_unknown_keys();
    d.node_a_index = index_of(s.nodes, d.node_a);
    d.node_b_index = index_of(s.nodes, d.node_b);
    for (const auto& [index, name, key] : {std::tuple{d.node_a_index, d.node_a, "[0]"}, std::tuple{d.node_b_index, d.node_b, "[1]"}})
      if (index < 0)
        n.fail(std::string("nodes") + key, "unknown node \"" + name + "\" (defined: " + names(s.nodes) + ")");
    if (d.node_a_index == d.node_b_index) n.fail("nodes", "expected two different nodes");
    if ((s.nodes[static_cast<size_t>(d.node_a_index)].position - s.nodes[static_cast<size_t>(d.node_b_index)].position).norm() <= 0.0)
      n.fail("nodes", "expected two nodes at different positions");
    d.section_index = index_of(s.sections, d.section);
    if (d.section_index < 0)
      n.fail("section", "unknown section \"" + d.section + "\" (defined: " + names(s.sections) + ")");
    require_submerged_geometry(n, d, s);
    if (index_of(s.elements, d.name) >= 0) n.fail("name", "expected a unique element name");
    s.elements.push_back(d);
  }
  if (node.has("point_masses"))
    for (const InputNode& n : node.sequence("point_masses")) {
      StructurePointMassDescription d;
      d.name = n.text("name");
      d.node = n.text("node");
      d.node_index = index_of(s.nodes, d.node);
      if (d.node_index < 0) n.fail("node", "unknown node \"" + d.node + "\" (defined: " + names(s.nodes) + ")");
      d.mass = n.positive("mass", "mass, kg");
      if (d.mass > max_structure_mass) n.fail("mass", "expected a mass up to 1e10 kg");
      if (n.has("offset")) d.offset = n.vector3("offset");
      d.inertia = inertia_tensor_of(n);
      n.reject_unknown_keys();
      s.point_masses.push_back(d);
    }
  if (node.has("springs"))
    for (const InputNode& n : node.sequence("springs")) {
      StructureSpringDescription d = read_spring(n, s);
      if (index_of(s.springs, d.name) >= 0) n.fail("name", "expected a unique spring name");
      s.springs.push_back(d);
    }
  if (!node.has("clamp"))
    node.fail("clamp", "expected {node: <name>, to: platform}: a structure must be clamped to the platform (it is "
                       "attached to nothing)");
  const InputNode clamp = node.child("clamp");
  s.clamp_node = clamp.text("node");
  (void)clamp.choice("to", {"platform"});
  clamp.reject_unknown_keys();
  s.clamp_index = index_of(s.nodes, s.clamp_node);
  if (s.clamp_index < 0)
    clamp.fail("node", "unknown node \"" + s.clamp_node + "\" (defined: " + names(s.nodes) + ")");
  // Every node carries an element, except the clamped node, which may be joined by springs alone (a flexible joint
  // between the platform and the structure's first node). A free node on springs alone would need its own mass
  // and rotary inertia in every direction; that is not offered yet.
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const int node_index = static_cast<int>(i);
    const auto element_uses = [&](const StructureElementDescription& e) {
      return e.node_a_index == node_index || e.node_b_index == node_index;
    };
    const auto spring_uses = [&](const StructureSpringDescription& k) {
      return k.node_a_index == node_index || k.node_b_index == node_index;
    };
    if (std::any_of(s.elements.begin(), s.elements.end(), element_uses)) continue;
    if (node_index == s.clamp_index && std::any_of(s.springs.begin(), s.springs.end(), spring_uses)) continue;
    nodes[i].fail("name", "expected every node to be used by an element (the clamped node: or by a spring), but "
                          "nothing uses node \"" + s.nodes[i].name + "\"");
  }
  require_wet_nodes_on_submerged_elements(nodes, s);
  require_connected(node, s);
  node.reject_unknown_keys();
  return s;
}

}  // namespace floatdyn
