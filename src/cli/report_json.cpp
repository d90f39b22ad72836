#include "src/cli/report_json.hpp"

#include <cmath>
#include <vector>

#include "src/cli/json.hpp"
#include "src/system/coupled_system.hpp"

namespace floatdyn::cli {

namespace {

std::vector<double> entries(const Vector6& x) { return std::vector<double>(x.data(), x.data() + 6); }

std::vector<double> diagonal(const Matrix6& M) { return {M(0, 0), M(1, 1), M(2, 2), M(3, 3), M(4, 4), M(5, 5)}; }

void write_dof_names(JsonWriter& w, const std::vector<int>& dofs) {
  w.begin_array();
  for (int i : dofs) w.string(CoupledSystem::coordinate_label(i));
  w.end_array();
}

}  // namespace

std::string statics_json(const StaticReport& report) {
  JsonWriter w;
  w.begin_object();
  w.key("platform").begin_object().key("offset").array(entries(report.offset)).end_object();
  w.key("lines").begin_array();
  for (const LineOutput& l : report.lines) {
    w.begin_object()
        .key("name").string(l.name)
        .key("fairlead_tension").number(l.fairlead_tension)
        .key("anchor_tension").number(l.anchor_tension)
        .key("seabed_length").number(l.seabed_length)
        .end_object();
  }
  w.end_array();
  w.key("residual").number(report.residual_norm);
  w.key("unrestrained");
  write_dof_names(w, report.unrestrained);
  w.end_object();
  return w.str();
}

std::string check_json(const ModelCheck& c, const EquivalentDrag* drag) {
  JsonWriter w;
  w.begin_object();
  w.key("mass").number(c.mass);
  w.key("centre_of_gravity").array({c.centre_of_gravity[0], c.centre_of_gravity[1], c.centre_of_gravity[2]});
  w.key("equilibrium").array(entries(c.equilibrium));
  w.key("displaced_volume").number(c.displaced_volume);
  w.key("mass_matrix_diagonal").array(diagonal(c.mass_matrix));
  w.key("hydrostatic_stiffness_diagonal").array(diagonal(c.hydrostatic_stiffness));
  w.key("mooring_stiffness_diagonal").array(diagonal(c.mooring_stiffness));
  w.key("total_stiffness_diagonal").array(diagonal(c.total_stiffness));
  w.key("natural_periods").array(entries(c.natural_periods));
  w.key("unrestrained");
  write_dof_names(w, c.unrestrained);
  w.key("coupled_modes").begin_array();
  for (const CoupledMode& m : c.coupled_modes)
    w.begin_object()
        .key("period")
        .number(m.period)
        .key("dominant_dof")
        .string(CoupledSystem::coordinate_label(m.dominant_dof))
        .key("shape")
        .array(entries(m.shape))
        .end_object();
  w.end_array();
  if (!c.structure_modes.empty()) {
    w.key("structure_mass").number(c.structure_mass);
    w.key("structure_submerged_elements").number(c.structure_submerged_elements);
    w.key("structure_surface_piercing_elements").number(c.structure_piercing_elements);
    w.key("structure_displaced_volume").number(c.structure_displaced_volume);
    w.key("structure_modes").begin_array();
    for (const StructureMode& m : c.structure_modes)
      w.begin_object()
          .key("frequency")
          .number(m.frequency)
          .key("platform_share")
          .number(m.platform_share)
          .key("dominant")
          .string(m.dominant)
          .end_object();
    w.end_array();
  }
  w.key("radiation_damping").array(entries(c.radiation_damping));
  w.key("rayleigh_damping_diagonal").array(diagonal(c.rayleigh_damping));
  w.key("lines").begin_array();
  for (const LineCheck& l : c.lines) {
    w.begin_object().key("name").string(l.name).key("fairlead_tension").number(l.fairlead_tension);
    w.key("anchor_tension").number(l.anchor_tension).key("seabed_length").number(l.seabed_length);
    if (l.anchor_end == "free") w.key("anchor_end").string("free");  // anchor_tension: the first element's
    if (l.elements > 0) {
      w.key("elements").number(l.elements).key("element_length").number(l.element_length);
      w.key("axial_damping").number(l.axial_damping).key("axial_damping_ratio").number(l.axial_damping_ratio);
      w.key("axial_mode_frequency").number(l.axial_mode_frequency);
    }
    if (l.bending_stiffness > 0.0) {
      w.key("bending_stiffness").number(l.bending_stiffness);
      w.key("anchor_end").string(l.anchor_end).key("anchor_moment").number(l.anchor_moment);
      w.key("fairlead_end").string(l.fairlead_end).key("fairlead_moment").number(l.fairlead_moment);
    }
    w.end_object();
  }
  w.end_array();
  if (drag != nullptr) {
    w.key("equivalent_drag").begin_object().key("current").number(drag->current);
    w.key("projected_area").number(drag->projected_area).key("platform_cd").number(drag->platform_cd);
    w.key("line_force").number(drag->line_force).key("mooring_cd").number(drag->mooring_cd);
    w.key("quasi_static_cd").number(drag->quasi_static_cd).end_object();
  }
  w.end_object();
  return w.str();
}

std::string catenary_json(const CatenarySolution& s) {
  JsonWriter w;
  w.begin_object()
      .key("fairlead_h").number(s.fairlead_h)
      .key("fairlead_v").number(s.fairlead_v)
      .key("anchor_h").number(s.anchor_h)
      .key("anchor_v").number(s.anchor_v)
      .key("seabed_length").number(s.seabed_length)
      .key("fairlead_tension").number(std::hypot(s.fairlead_h, s.fairlead_v))
      .end_object();
  return w.str();
}

}  // namespace floatdyn::cli
