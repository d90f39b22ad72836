#include "src/system/model_builder.hpp"

#include <numbers>

#include "models/hydro/linear_hydrostatics.hpp"
#include "models/hydro/potential_flow_load.hpp"
#include "models/hydro/radiation_memory.hpp"
#include "models/structure/gravity_load.hpp"
#include "models/structure/linear_load.hpp"
#include "models/waves/dispersion.hpp"
#include "models/waves/elevation_record.hpp"
#include "models/waves/wave_synthesis.hpp"
#include "src/io/input_error.hpp"
#include "src/io/wamit_excitation_file.hpp"
#include "src/system/structure_builder.hpp"

namespace floatdyn {

namespace {

WaveSpectrum spectrum_of(const WaveDescription& w) {
  const JonswapNormalisation n = w.normalisation == "goda" ? JonswapNormalisation::goda : JonswapNormalisation::hm0;
  if (w.spectrum == "table") return WaveSpectrum::table(w.table_frequency, w.table_density);
  if (w.spectrum == "pierson_moskowitz") return WaveSpectrum::pierson_moskowitz(w.hs, w.tp, n);
  return WaveSpectrum::jonswap(w.hs, w.tp, w.gamma, n);
}

SynthesisSettings synthesis_of(const WaveDescription& w) {
  SynthesisSettings s;
  s.count = w.components;
  s.f_min = w.f_min;
  s.f_max = w.f_max;
  s.spacing = w.spacing == "equal_energy" ? FrequencySpacing::equal_energy : FrequencySpacing::equal;
  s.jitter = w.jitter;
  s.seed = static_cast<std::uint64_t>(w.seed);
  s.heading = w.heading;
  return s;
}

std::shared_ptr<const SeaState> make_sea(const EnvironmentDescription& env, SeaCondition condition) {
  WaveSettings settings;
  settings.depth = env.depth;
  settings.g = env.g;
  settings.rho = env.rho;
  settings.wheeler_stretching = env.waves.wheeler_stretching;
  settings.series_kinematics = env.waves.kinematics == "series";
  settings.ramp_time = env.waves.ramp_time;
  auto sea = std::make_shared<SeaState>();
  const WaveDescription& w = env.waves;
  if (condition == SeaCondition::still_water || w.type == "still") {
    sea->waves = WaveField(settings, {});
  } else if (w.type == "regular") {
    sea->waves = WaveField::regular(settings, w.height, w.period, w.heading, w.phase);
  } else if (w.type == "irregular") {
    sea->waves = WaveField(settings, synthesize(spectrum_of(w), synthesis_of(w), env.depth, env.g));
  } else if (w.type == "record") {
    sea->waves = WaveField(settings, components_from_record(w.record_time, w.record_elevation, env.depth, env.g,
                                                            w.heading, w.record_f_max));
  }
  const CurrentDescription& c = env.current;
  if (c.type == "uniform") sea->current = Current::uniform(c.speed, c.heading);
  if (c.type == "power_law") sea->current = Current::power_law(c.speed, c.heading, env.depth, c.exponent);
  return sea;
}

// Every line (either model) must lie above the seabed at its anchor and be heavier than water.
void check_line_ends(const ModelDescription& model, const MooringLineDescription& l, const LineTypeDescription& type,
                     bool anchor_below_fairlead) {
  const MooringDescription& m = model.mooring;
  if (!(submerged_weight(type, model.environment.rho, model.environment.g) > 0.0))
    throw InputError(model.source_of("mooring.line_types." + type.name), "mooring.line_types." + type.name,
                     "expected a line heavier than the water it displaces (mass_per_length > rho pi d^2 / 4)");
  const Vector3 anchor = m.points[static_cast<size_t>(l.anchor_index)].position;
  const Vector3 fairlead = m.points[static_cast<size_t>(l.fairlead_index)].position;
  if (anchor.z() < -model.environment.depth - 1e-6)
    throw InputError(model.source_of("mooring.points." + l.anchor), "mooring.points." + l.anchor,
                     "expected an anchor on or above the seabed (z >= -depth)");
  if (anchor_below_fairlead && anchor.z() >= fairlead.z())
    throw InputError(model.source_of("mooring.points." + l.anchor), "mooring.points." + l.anchor,
                     "expected an anchor below its fairlead (a quasi-static line hangs from its fairlead)");
}

std::unique_ptr<QuasiStaticMooring> make_mooring(const ModelDescription& model, const MooringDescription& m) {
  std::vector<MooredLine> lines;
  for (size_t i = 0; i < m.lines.size(); ++i) {
    const MooringLineDescription& l = m.lines[i];
    const LineTypeDescription& type = m.line_types[static_cast<size_t>(l.line_type_index)];
    check_line_ends(model, l, type, true);
    if (!l.segments.empty()) {
      const std::string path = "mooring.lines[" + std::to_string(i) + "]";
      throw InputError(model.source_of(path), path, "expected a line of one segment: a line of several joined at free "
                                                    "points (clump weights, buoys) needs mooring.model: dynamic");
    }
    CatenaryLine line;
    line.length = l.length;
    line.axial_stiffness = type.axial_stiffness;
    line.weight = submerged_weight(type, model.environment.rho, model.environment.g);
    line.seabed_friction = type.seabed_friction;
    const std::string path = "mooring.lines[" + std::to_string(i) + "]";
    const Vector3 anchor = m.points[static_cast<size_t>(l.anchor_index)].position;
    const Vector3 fairlead = m.points[static_cast<size_t>(l.fairlead_index)].position;
    QuasiStaticLine qs(l.name, line, anchor);
    try {
      // At the platform's rest position the line must have a catenary equilibrium (a line piled on the
      // seabed there is taken for an input mistake; during a run the pile is allowed).
      const Vector3 d = fairlead - anchor;
      (void)solve_catenary(line, std::hypot(d.x(), d.y()), d.z());
    } catch (const CatenaryError& e) {
      throw InputError(model.source_of(path + ".length"), path + ".length",
                       std::string("no catenary equilibrium at rest: ") + e.what());
    }
    lines.push_back({std::move(qs), fairlead});
  }
  return std::make_unique<QuasiStaticMooring>(std::move(lines));
}

// The line type of a line whose elements are element_length long (m): a negative axial_damping is -zeta and
// resolves to BA = zeta L_e sqrt(EA w) (N s, axial_damping_for_ratio), so it depends on the line's L / N.
LineType line_type_of(const LineTypeDescription& t, double element_length) {
  LineType out;
  out.diameter = t.diameter;
  out.mass_per_length = t.mass_per_length;
  out.axial_stiffness = t.axial_stiffness;
  out.axial_damping = t.axial_damping;
  if (t.axial_damping < 0.0) out.axial_damping = axial_damping_for_ratio(-t.axial_damping, element_length, out);
  out.added_mass_normal = t.added_mass_normal;
  out.added_mass_tangential = t.added_mass_tangential;
  out.drag_normal = t.drag_normal;
  out.drag_tangential = t.drag_tangential;
  out.friction_axial = t.friction_axial;
  out.friction_transverse = t.friction_transverse;
  out.bending_stiffness = t.bending_stiffness;
  out.torsional_stiffness = t.torsional_stiffness;
  return out;
}

Seabed seabed_for(const ModelDescription& model, const LineTypeDescription& type) {
  const SeabedDescription& s = model.mooring.seabed;
  const SeabedPlane plane =
      s.sloped ? SeabedPlane::sloped(s.point, s.normal) : SeabedPlane::flat(model.environment.depth);
  if (s.contact == "none") return Seabed{};
  if (s.contact == "constraint") return Seabed::constraint(plane, s.friction_velocity);
  const double penetration = s.penetration > 0.0 ? s.penetration : type.diameter;
  const double w = submerged_weight(type, model.environment.rho, model.environment.g);
  const Seabed seabed = Seabed::penalty(
      plane, SeabedPenalty::for_line(w, type.mass_per_length, penetration, s.damping_ratio), s.friction_velocity);
  if (s.friction_model != "stick_slip") return seabed;
  // Bristle damping time tau = 2 zeta sqrt(m d_s / (mu w)) for this line type (stick_slip_friction.hpp).
  const double mu = std::max(type.friction_axial, type.friction_transverse);
  StickSlipFriction law;
  law.stick_displacement = s.stick_displacement;
  law.damping_time = stick_slip_damping_time(s.stick_damping_ratio, type.mass_per_length, w, mu, s.stick_displacement);
  law.slip_velocity = s.slip_velocity;
  return seabed.with_stick_slip(law);
}

constexpr const char* potential_flow_key = "platform.potential_flow";

// The first-order excitation of the sea's components from the .3 (none without a .3 or without waves); a
// component outside the table's headings or frequencies is an InputError naming the .3 and the key.
WaveExcitation excitation_of(const ModelDescription& model, const SeaState& sea) {
  const PotentialFlowDescription& p = model.potential_flow;
  if (!p.excitation || sea.waves.components().empty()) return {};
  const std::string key = std::string(potential_flow_key) + ".wamit_3";
  for (const WaveComponent& c : sea.waves.components()) require_heading_in_table(*p.excitation, c.heading, p.excitation_file);
  try {
    return WaveExcitation(*p.excitation, sea.waves);
  } catch (const std::invalid_argument& e) {
    throw InputError(model.source_of(key), key, std::string("the sea's wave components against ") + p.excitation_file +
                                                    ": " + e.what());
  }
}

// F_0 of LinearHydrostatics: the keys' V_0 and (x_b, y_b), else the buoyancy of the potential_flow members at rest.
Vector6 mean_buoyancy(const ModelDescription& model, const std::shared_ptr<const SeaState>& still) {
  const PotentialFlowDescription& p = model.potential_flow;
  const double rho_g = model.environment.rho * model.environment.g;
  Vector6 F = Vector6::Zero();
  if (p.displaced_volume) {
    const std::vector<double> xy = p.centre_of_buoyancy.value_or(std::vector<double>{0.0, 0.0});
    F[2] = rho_g * *p.displaced_volume;
    F[3] = F[2] * xy[1];
    F[4] = -F[2] * xy[0];
    return F;
  }
  const MemberLoads members(still, model.members, MemberLoadTerms::potential_flow_hydrostatics);
  if (members.strips().empty()) {
    const std::string key = std::string(potential_flow_key) + ".displaced_volume";
    throw InputError(model.source_of(potential_flow_key), key,
                     "expected displaced_volume (m^3): no potential_flow member gives the mean buoyancy");
  }
  const Vector6 zero = Vector6::Zero();
  const Vector6 Q = members.generalized_force(0.0, BodyMotion<double>::from_coordinates(zero, zero, zero));
  F.segment<3>(2) = Q.segment<3>(2);
  F[5] = 0.0;
  if (p.centre_of_buoyancy) {
    F[3] = F[2] * (*p.centre_of_buoyancy)[1];
    F[4] = -F[2] * (*p.centre_of_buoyancy)[0];
  }
  return F;
}

// The potential-flow loads on the body (A_inf, excitation, hydrostatics) and the radiation memory for the system.
PlatformRadiation add_potential_flow(const ModelDescription& model, BuiltModel& out) {
  const PotentialFlowDescription& p = model.potential_flow;
  out.body->add_load(std::make_unique<PotentialFlowLoad>(*p.radiation.added_mass_infinite_frequency,
                                                         excitation_of(model, *out.sea)));
  const std::shared_ptr<const SeaState> still = build_sea(model, SeaCondition::still_water);
  if (p.hydrostatics == "wamit")
    out.body->add_load(std::make_unique<LinearHydrostatics>(p.hydrostatic_stiffness, mean_buoyancy(model, still)));
  else
    out.body->add_load(std::make_unique<MemberLoads>(still, model.members, MemberLoadTerms::potential_flow_hydrostatics));
  PlatformRadiation radiation;
  try {
    if (p.memory == "state_space")
      radiation.states = with_unit_input(fit_radiation_state_space(p.radiation, p.fit, p.pair_threshold));
    else if (p.memory == "convolution")
      radiation.convolution = radiation_convolution(p.radiation, p.convolution_dt, p.convolution_duration, p.pair_threshold);
  } catch (const std::invalid_argument& e) {
    const std::string key = std::string(potential_flow_key) + ".memory";
    throw InputError(model.source_of(key), key, std::string("the radiation memory of ") + p.radiation_file + ": " + e.what());
  }
  return radiation;
}

}  // namespace

std::vector<AttachedLine> build_dynamic_lines(const ModelDescription& model) {
  const MooringDescription& m = model.mooring;
  DynamicLineSettings settings;
  settings.mass = m.mass == "consistent" ? MassModel::consistent : MassModel::lumped;
  std::vector<AttachedLine> out;
  for (size_t i = 0; i < m.lines.size(); ++i) {
    const MooringLineDescription& l = m.lines[i];
    const LineTypeDescription& type = m.line_types[static_cast<size_t>(l.line_type_index)];
    check_line_ends(model, l, type, false);
    const Vector3 anchor = m.points[static_cast<size_t>(l.anchor_index)].position;
    try {
      std::vector<LineSection> sections{{line_type_of(type, l.length / l.elements), l.length, l.elements}};
      std::vector<LineJoint> joints;
      for (const LineSegmentDescription& s : l.segments) {
        const LineTypeDescription& t = m.line_types[static_cast<size_t>(s.line_type_index)];
        if (t.bending_stiffness > 0.0 || type.bending_stiffness > 0.0)
          throw std::invalid_argument("a line of several segments cannot be a beam line (EI > 0)");
        sections.push_back({line_type_of(t, s.length / s.elements), s.length, s.elements});
        joints.push_back({s.joint_mass, s.joint_volume});
      }
      const Vector3& fairlead = m.points[static_cast<size_t>(l.fairlead_index)].position;
      DynamicLineSettings line_settings = settings;
      line_settings.free_end = l.anchor_end == "free";
      if (!joints.empty()) {
        out.push_back({{l.name, DynamicLine(sections, anchor, seabed_for(model, type), line_settings, joints)}, fairlead});
      } else if (type.bending_stiffness > 0.0) {  // a beam line, straight reference towards the fairlead at rest
        BeamLine beam(sections, anchor, fairlead, seabed_for(model, type), line_settings, {},
                      l.anchor_end == "clamped" ? AnchorEnd::clamped : AnchorEnd::pinned,
                      l.fairlead_end == "clamped" ? FairleadEnd::clamped : FairleadEnd::pinned);
        out.push_back({{l.name, beam.truss(), std::move(beam)}, fairlead});
      } else {
        out.push_back({{l.name, DynamicLine(sections, anchor, seabed_for(model, type), line_settings)}, fairlead});
      }
    } catch (const std::invalid_argument& e) {
      const std::string path = "mooring.lines[" + std::to_string(i) + "]";
      throw InputError(model.source_of(path), path, e.what());
    }
  }
  return out;
}

double submerged_weight(const LineTypeDescription& type, double rho, double g) {
  const double area = std::numbers::pi * type.diameter * type.diameter / 4.0;
  return (type.mass_per_length - rho * area) * g;
}

std::shared_ptr<const SeaState> build_sea(const ModelDescription& model, SeaCondition condition) {
  try {
    return make_sea(model.environment, condition);
  } catch (const std::invalid_argument& e) {
    throw InputError(model.source_of("environment.waves"), "environment.waves", e.what());
  }
}

BuiltModel build_model(const ModelDescription& model, SeaCondition condition) {
  BuiltModel out;
  out.sea = build_sea(model, condition);
  const MassProperties mass = combine(model.masses);
  out.body = std::make_shared<RigidBody>(mass);
  out.body->add_load(std::make_unique<GravityLoad>(mass, model.environment.g));

  auto hydro = std::make_unique<MemberLoads>(out.sea, model.members);
  out.hydrodynamics = hydro.get();
  out.body->add_load(std::move(hydro));

  std::vector<AttachedLine> dynamic_lines;
  if (!model.mooring.lines.empty()) {
    // A quasi-static line must have a catenary equilibrium at rest; a dynamic line (a jumper or riser may
    // hang between two points above the seabed) is accepted whenever its own statics finds one.
    if (model.mooring.model == "dynamic") {
      dynamic_lines = build_dynamic_lines(model);
    } else {
      auto mooring = make_mooring(model, model.mooring);
      out.mooring = mooring.get();
      out.body->add_load(std::move(mooring));
    }
  }
  if (!model.linear_damping.isZero() || !model.linear_stiffness.isZero())
    out.body->add_load(std::make_unique<LinearLoad>("linear", model.linear_damping, model.linear_stiffness));
  if (!model.hydro.radiation.damping.isZero()) {
    const Matrix6 C = model.hydro.radiation.damping.asDiagonal();
    out.body->add_load(std::make_unique<LinearLoad>("radiation_damping", C, Matrix6::Zero()));
  }
  PlatformRadiation radiation;
  if (model.potential_flow.enabled) radiation = add_potential_flow(model, out);
  std::optional<ClampedStructure> structure;
  if (model.structure.enabled) structure = build_structure(model);
  out.system = std::make_unique<CoupledSystem>(out.body, out.sea, std::move(dynamic_lines), std::move(radiation),
                                               std::move(structure));
  return out;
}

}  // namespace floatdyn
