// Everything a model file says, as plain data in SI units and radians: what the reader produces and the
// builder consumes. Defaults here are the documented defaults of the model-file format (docs/model-file.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/common/vec.hpp"
#include "models/hydro/excitation_table.hpp"
#include "models/hydro/kernel_realization.hpp"
#include "models/hydro/member.hpp"
#include "models/hydro/radiation_coefficients.hpp"
#include "models/structure/beam_section.hpp"
#include "models/structure/mass_properties.hpp"
#include "src/io/input_origins.hpp"

namespace floatdyn {

struct WaveDescription {
  std::string type = "still";      // still | regular | irregular | record
  double height = 0.0;             // m (regular)
  double period = 0.0;             // s (regular)
  double heading = 0.0;            // rad, direction of travel
  double phase = 0.0;              // rad
  bool wheeler_stretching = true;
  std::string kinematics = "series";  // series | direct (models/waves/series_kinematics.hpp)
  double ramp_time = 0.0;          // s
  // irregular: a spectrum synthesised into components
  std::string spectrum = "jonswap";  // jonswap | pierson_moskowitz | table
  double hs = 0.0;                 // m
  double tp = 0.0;                 // s
  double gamma = 3.3;              // JONSWAP peak enhancement
  std::string normalisation = "hm0";  // hm0 (m0 = Hs^2/16 exactly) | goda (the paper's Eq. 8)
  std::vector<double> table_frequency;  // Hz (spectrum: table)
  std::vector<double> table_density;    // m^2/Hz
  int components = 200;
  double f_min = 0.0, f_max = 0.0;  // Hz; 0: the synthesis default band
  std::string spacing = "equal";    // equal | equal_energy
  double jitter = 0.0;
  long long seed = 1;
  // record: an elevation time series at the origin
  std::vector<double> record_time;      // s
  std::vector<double> record_elevation; // m
  double record_f_max = 0.0;            // Hz; 0: up to the Nyquist frequency
};

struct CurrentDescription {
  std::string type = "none";       // none | uniform | power_law
  double speed = 0.0;              // m/s, at the surface
  double heading = 0.0;            // rad
  double exponent = 1.0 / 7.0;     // power law
};

struct EnvironmentDescription {
  double depth = 0.0;              // m
  double rho = 1025.0;             // kg/m^3
  double g = 9.80665;              // m/s^2
  WaveDescription waves;
  CurrentDescription current;
};

struct LineTypeDescription {
  std::string name;
  double diameter = 0.0;           // m, volume-equivalent diameter (buoyancy, Morison)
  double mass_per_length = 0.0;    // kg/m, in air
  double axial_stiffness = 0.0;    // N, EA
  double seabed_friction = 0.0;    // CB (quasi-static); default of the dynamic friction coefficients
  // dynamic model only
  double axial_damping = 0.0;      // N s, BA; a negative value is -zeta, the fraction of critical damping of
                                   // the element's axial mode (MoorDyn's convention), resolved per line by
                                   // the builder (axial_damping_for_ratio, models/mooring/line_type.hpp)
  double added_mass_normal = 1.0;  // Can
  double added_mass_tangential = 0.0;  // Cat
  double drag_normal = 1.2;        // Cdn, on d L
  double drag_tangential = 0.0;    // Cdt, on pi d L
  double friction_axial = 0.0;     // seabed Coulomb coefficient along the line
  double friction_transverse = 0.0;  // across the line
  double bending_stiffness = 0.0;    // N m^2, EI: > 0 makes the line a beam line (dynamic model only)
  double torsional_stiffness = 0.0;  // N m^2, GJ (0: EI / 1.3, models/mooring/beam_line.hpp)
};

struct MooringPointDescription {
  std::string name;
  std::string type;                // fixed (world) | body (moves with the platform)
  Vector3 position = Vector3::Zero();  // m, world for fixed points, body frame for body points
};

// A further segment of a line in series with the one before it, joined at a free point that may carry a point mass
// and a displaced volume (MoorDyn's Free point between two lines: a clump weight or a buoy).
struct LineSegmentDescription {
  std::string joint;               // the free point's name
  double joint_mass = 0.0;         // kg
  double joint_volume = 0.0;       // m^3
  std::string type;                // a line type name
  double length = 0.0;             // m, unstretched
  int elements = 50;               // truss elements
  int line_type_index = -1;        // resolved by the reader
};

struct MooringLineDescription {
  std::string name;
  std::string type;                // a line type name
  double length = 0.0;             // m, unstretched
  std::string anchor;              // point name
  std::string fairlead;            // point name
  int elements = 50;               // dynamic model: truss elements
  // pinned | clamped (a beam line's anchor holds its rotation: beam_line.hpp) | free (a dynamic truss line's node 0
  // is a free end, laid out towards the anchor point at first: dynamic_line.hpp)
  std::string anchor_end = "pinned";
  std::string fairlead_end = "pinned";  // pinned | clamped (a beam line's fairlead turns with the body)
  int line_type_index = -1;        // resolved by the reader
  int anchor_index = -1;
  int fairlead_index = -1;
  // The segments after the first (type, length, elements above: the anchor's) towards the fairlead; dynamic
  // model only. Empty for a line of one segment.
  std::vector<LineSegmentDescription> segments;
};

// The seabed of the dynamic model: contact "penalty" (smoothed, penetration = the static penetration of a
// resting line, default its diameter), "constraint" (unilateral, algebraic rows and events: IDA) or "none".
struct SeabedDescription {
  std::string contact = "penalty";
  double penetration = 0.0;        // m; 0: each line type's diameter
  double damping_ratio = 1.0;      // of a node on the penalty spring
  double friction_velocity = 0.01; // m/s, regularisation of Coulomb friction
  // friction.model: "regularised" (Coulomb, friction_velocity) or "stick_slip" (a bristle per node,
  // models/mooring/stick_slip_friction.hpp) with its stick displacement d_s (m), bristle damping ratio and the
  // ramp's slip velocity v_s (m/s).
  std::string friction_model = "regularised";
  double stick_displacement = 0.0;
  double stick_damping_ratio = 1.0;
  double slip_velocity = 1e-4;
  bool sloped = false;             // a plane through `point` with unit `normal` instead of z = -depth
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
};

struct MooringDescription {
  std::string model = "quasi-static";  // quasi-static | dynamic
  std::string mass = "lumped";         // dynamic: lumped | consistent
  SeabedDescription seabed;
  std::vector<LineTypeDescription> line_types;
  std::vector<MooringPointDescription> points;
  std::vector<MooringLineDescription> lines;
};

struct NewmarkDescription {
  double beta = 0.25;
  double gamma = 0.5;
  double alpha = -0.1;             // used by the hht integrator only
  double newton_tolerance = 1e-10;
  int max_newton_iterations = 25;
  bool jacobian_reuse = true;      // modified Newton (NewmarkSettings::reuse_jacobian)
  double jacobian_max_rate = 0.2;  // re-form J when the corrections contract slower than this
  int jacobian_max_age = 20;       // steps
  bool carry_newton_rate = true;   // the first iteration's test uses the kept J's rate (NewmarkSettings)
};

// IDA and CVODE settings. Absolute tolerances scale with rtol: atol = rtol * length_scale for lengths (m),
// rtol * angle_scale for angles (rad), and the same numbers per second for their rates.
struct AdaptiveDescription {
  double rtol = 1e-6;
  double length_scale = 1.0;         // m
  double angle_scale = 0.01;         // rad
  int max_order = 5;                 // BDF order limit (1..5)
  double max_step = 0.0;             // s, 0: none
  std::string linear_solver = "reduced";  // IDA: reduced (n x n KLU) | full (2n x 2n SUNMatrix_Sparse)
  double nonlinear_convergence = 0.0;    // Newton stop as a fraction of the error tolerance; 0: SUNDIALS' default
  bool carry_acceleration_rate = true;  // CVODE: the right-hand sides' Newton carries M's rate (CvodeSettings)
  bool extrapolate_acceleration_guess = true;  // CVODE: new times start a's Newton from extrapolated a (CvodeSettings)
  std::string method = "ESDIRK547L2SA2";  // ESDIRK: the table (EsdirkSettings::method)
  double jacobian_cj_change = 0.5;       // IDA: relative change of c_j that re-forms the Jacobian (IdaSettings;
                                         // IDA's own default is 0.25, docs/model-file.md says why 0.5)
};

// The prescribed-motion mode: the platform does not move by itself; it translates as given and the dynamic
// lines' fairleads follow (like MoorDyn's driver). type none | harmonic | table.
struct PrescribedMotionDescription {
  std::string type = "none";
  Vector3 amplitude = Vector3::Zero();  // m, harmonic: offset A sin(2 pi t / T + phase)
  double period = 0.0;                  // s
  double phase = 0.0;                   // rad
  double ramp_time = 0.0;               // s
  std::vector<double> times;            // s, table
  std::vector<Vector3> offsets;         // m, table: platform offset at each time (cubic spline between)
};

// A run longer than this is taken for a mistake in simulation.dt, duration or output_dt (the counts are also
// converted to integers, which must not overflow): fixed time steps (duration / dt) and output rows
// (duration / output_dt).
constexpr double max_time_steps = 1e9;
constexpr double max_output_rows = 1e8;

struct SimulationDescription {
  std::string integrator = "newmark";  // newmark | hht | ida | cvode
  double dt = 0.05;                 // s; for ida and cvode the first step (0: their estimate)
  double duration = 0.0;            // s
  double output_dt = 0.0;           // s (default: dt)
  // The iteration matrix's solver: auto (a block tridiagonal LU when the matrix is one, one line's, else KLU) | klu
  std::string direct_solver = "auto";
  NewmarkDescription newmark;
  AdaptiveDescription ida;
  AdaptiveDescription cvode;
  AdaptiveDescription esdirk;
  bool start_from_equilibrium = true;
  Vector6 initial_offset = Vector6::Zero();    // added to the start position (m, rad)
  Vector6 initial_velocity = Vector6::Zero();  // m/s, rad/s
  PrescribedMotionDescription prescribed;
  int line_nodes_every = 0;         // write dynamic lines' node positions every k-th output (0: never)
  bool line_tensions = false;       // write the tension of every element of dynamic lines
  bool force_components = false;    // write the platform's hydrodynamic force by term and the mooring force
  bool power = false;               // write the power of each damping source on the platform and the lines (W)
};

// Linear radiation damping per platform coordinate (MODEL §2.6): given directly, or the band average of a
// B_ii(f) table (plain or WAMIT .1); `source` says which, for reports.
struct RadiationDampingDescription {
  Vector6 damping = Vector6::Zero();          // kg/s for translations, N m s/rad for rotations
  std::vector<std::string> source = std::vector<std::string>(6);
  double band_min = 0.0, band_max = 0.0;      // Hz, the averaging band of tables
};

// Rayleigh damping C = alpha (M + M_a) + beta K (MODEL §1, Eq. 5-6) from two target modes: natural periods
// (s) and damping ratios; M + M_a and K are the system's at its still-water equilibrium.
struct RayleighDescription {
  bool enabled = false;
  double period1 = 0.0, ratio1 = 0.0;
  double period2 = 0.0, ratio2 = 0.0;
};

// Potential-flow hydrodynamics of the platform from WAMIT outputs (issue 14; `platform.potential_flow`), made
// dimensional when read: A_inf in the mass matrix, the radiation memory (`memory`), first-order excitation from
// the .3 and hydrostatics from the .hst or from the potential_flow members' wetted geometry.
struct PotentialFlowDescription {
  bool enabled = false;
  std::string radiation_file, excitation_file, hydrostatics_file;  // as resolved, for messages
  RadiationCoefficients radiation;                                 // .1
  std::optional<ExcitationTable> excitation;                       // .3 (none: no wave excitation)
  Matrix6 hydrostatic_stiffness = Matrix6::Zero();                 // .hst
  std::string memory = "state_space";   // state_space | convolution | none
  std::string hydrostatics = "wamit";   // wamit | members
  std::optional<double> displaced_volume;                          // m^3 (default: the members' at rest)
  std::optional<std::vector<double>> centre_of_buoyancy;           // m, (x, y) (default: the members')
  bool all_members = false;             // every member a potential_flow member (HydroDyn's PropPot)
  double pair_threshold = 1e-2;         // radiation_memory.hpp
  RealizationSettings fit;              // state_space
  double convolution_dt = 0.025, convolution_duration = 100.0;  // s
};

struct HydroDescription {
  bool axial_froude_krylov = true;  // the paper's "DynPre" on slender members (with / without)
  RadiationDampingDescription radiation;
  RayleighDescription rayleigh;
};

// The flexible structure (issue 13; `structure`): geometrically exact beam elements between named nodes, point
// masses, clamped at one node to the platform. Positions are in the body frame at rest (the world frame with the
// platform at q = 0). Element e with `divisions` n is n beam elements of equal length on nodes generated between
// its two nodes; a tapered tube section is piecewise constant over them (each sub-element's properties at its
// midpoint).
struct StructureNodeDescription {
  std::string name;
  Vector3 position = Vector3::Zero();   // m, body frame
};

struct StructureSectionDescription {
  std::string name;
  bool tube = false;                    // D and t with E, G, rho (tubular_section), else the resultants below
  double D_a = 0.0, D_b = 0.0;          // m, outer diameter at the element's first and second node
  double t_a = 0.0, t_b = 0.0;          // m, wall thickness
  double E = 0.0, G = 0.0, rho = 0.0;   // Pa, Pa, kg/m^3
  BeamSection resultants;               // EA, GA, GJ, EI, mass and rotary inertia per length (not a tube)
};

struct StructureElementDescription {
  std::string name;
  std::string node_a, node_b, section;
  int divisions = 1;
  int node_a_index = -1, node_b_index = -1, section_index = -1;  // resolved by the reader
  // A submerged element (Cd or Ca given) carries Morison loads and buoyancy (structure_hydrodynamics.hpp).
  bool submerged = false;
  double Cd = 0.0, Ca = 0.0, CdAx = 0.0, CaAx = 0.0;  // normal and axial drag and added-mass coefficients
  double D = 0.0;  // m, the hydrodynamic diameter of a resultant section (a tube's is its own outer diameter)
  // Set by the reader for a submerged element that comes within its radius of the still-water level (or above):
  // it is cut at the instantaneous surface (models/structure/surface_piercing_element.hpp).
  bool surface_piercing = false;
};

struct StructurePointMassDescription {
  std::string name;
  std::string node;
  int node_index = -1;
  double mass = 0.0;                    // kg
  Vector3 offset = Vector3::Zero();     // m, centre of gravity from the node, body frame at rest
  Matrix3 inertia = Matrix3::Zero();    // kg m^2, about the centre of gravity
};

// A linear 6-DOF spring and damper (models/structure/spring_element.hpp) between two coincident structure nodes,
// or from a node to the ground (node_a empty): a flexible joint, a bushing, a foundation's stiffness.
struct StructureSpringDescription {
  std::string name;
  std::string node_a, node_b;           // node_a empty: the ground
  int node_a_index = -1, node_b_index = -1;  // resolved by the reader; -1: the ground
  Matrix6 stiffness = Matrix6::Zero();  // K, body axes at rest: N/m, N/rad, N m/m, N m/rad
  Matrix6 damping = Matrix6::Zero();    // C: the same per m/s and rad/s
};

struct StructureDescription {
  bool enabled = false;
  std::string mass = "lumped";          // lumped | consistent (models/structure/beam_structure.hpp)
  double alpha = 0.0, beta = 0.0;       // Rayleigh damping of every element: 1/s on the mass, s on the stiffness
  std::vector<StructureNodeDescription> nodes;
  std::vector<StructureSectionDescription> sections;
  std::vector<StructureElementDescription> elements;
  std::vector<StructurePointMassDescription> point_masses;
  std::vector<StructureSpringDescription> springs;
  std::string clamp_node;               // clamped to the platform
  int clamp_index = -1;
};

struct ModelDescription {
  std::string name;
  std::string file;                 // where it was read from
  InputOrigins origins;             // the file, base file or --set that each key path's value came from
  EnvironmentDescription environment;
  HydroDescription hydro;
  std::vector<RigidMass> masses;    // platform, ballast, tower, RNA, ...
  std::vector<Member> members;      // already repeated over their headings
  PotentialFlowDescription potential_flow;
  Matrix6 linear_damping = Matrix6::Zero();
  Matrix6 linear_stiffness = Matrix6::Zero();
  MooringDescription mooring;
  StructureDescription structure;
  SimulationDescription simulation;
  // Remarks on the input that do not stop the run (a MoorDyn file's options that floatdyn ignores, values the
  // environment overrides), each one line "<file>[:<line>]: ..."; the commands print them on stderr.
  std::vector<std::string> notes;

  // What an error about the value at key_path names: the file (or --set) it came from.
  std::string source_of(const std::string& key_path) const { return origins.source_of(key_path, file); }
};

}  // namespace floatdyn
