#include "src/io/model_reader.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <filesystem>

#include <Eigen/Eigenvalues>

#include "models/hydro/radiation_damping.hpp"
#include "models/mooring/catenary.hpp"
#include "models/mooring/line_type.hpp"
#include "src/io/damping_table.hpp"
#include "src/io/wamit_excitation_file.hpp"
#include "src/io/wamit_hydrostatics_file.hpp"
#include "src/io/wamit_radiation_file.hpp"
#include "src/io/elevation_file.hpp"
#include "src/io/input_error.hpp"
#include "src/io/moordyn_file.hpp"
#include "src/io/numeric_table.hpp"
#include "src/io/raft_file.hpp"
#include "src/io/windio_file.hpp"
#include "src/io/structure_reader.hpp"

namespace floatdyn {

namespace {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double max_jonswap_gamma = 20.0;
// Magnitudes beyond any floating structure (a supertanker is 5e8 kg, a steel bar of 1 m^2 has EA 2e11 N): a
// larger value is taken for a typo, and it would drive the linearised modes and the catenary past double range.
constexpr double max_mass = 1e10;                  // kg, one rigid mass
constexpr double max_inertia = 1e16;               // kg m^2
constexpr double max_linear_coefficient = 1e15;    // platform.linear matrices, SI units
constexpr double max_axial_stiffness = 1e13;       // N
constexpr double max_mass_per_length = 1e5;        // kg/m
constexpr double max_line_diameter = 10.0;         // m
constexpr double max_axial_damping_ratio = 10.0;   // -, zeta of a negative axial_damping
constexpr int max_line_elements = 100000;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// A per-station coefficient: a single number for all stations, or one number per station.
std::vector<double> station_values(const InputNode& node, const std::string& key, size_t count,
                                   double fallback) {
  std::vector<double> values;
  if (!node.has(key)) return std::vector<double>(count, fallback);
  if (node.is_sequence(key)) {
    values = node.numbers(key, count);
  } else {
    values.assign(count, node.number(key));
  }
  for (size_t i = 0; i < values.size(); ++i)
    if (!(values[i] >= 0.0))
      node.fail(key, "expected non-negative coefficients, got " + number_text(values[i]) + " at station " +
                         std::to_string(i));
  return values;
}

// A heading list (deg): a number or a sequence of numbers; default one heading of 0.
std::vector<double> headings(const InputNode& node, const std::string& key) {
  if (!node.has(key)) return {0.0};
  std::vector<double> out = node.is_sequence(key) ? node.numbers(key) : std::vector<double>{node.number(key)};
  if (out.empty()) node.fail(key, "expected at least one heading (deg)");
  for (double& h : out) h *= degree;
  return out;
}

// The inertia tensor of a real body has principal moments I1 <= I2 <= I3 with 0 <= I1, I3 <= I1 + I2 (the
// triangle inequality: I3 = integral of (x^2 + y^2) dm <= I1 + I2 = integral of (x^2 + y^2 + 2 z^2) dm), all
// below max_inertia.
void check_principal_moments(const InputNode& node, const Matrix3& I) {
  if (!(I.cwiseAbs().maxCoeff() <= max_inertia))
    node.fail("inertia", "expected moments and products of inertia up to 1e16 kg m^2");
  const Eigen::SelfAdjointEigenSolver<Matrix3> solver(I, Eigen::EigenvaluesOnly);
  const Vector3 p = solver.eigenvalues();  // ascending
  const double slack = 1e-9 * p[2];
  if (p[0] < -slack)
    node.fail("inertia", "expected a positive semi-definite inertia tensor, got a principal moment of " +
                             number_text(p[0]) + " kg m^2");
  if (p[2] > p[0] + p[1] + slack)
    node.fail("inertia", "expected principal moments that satisfy the triangle inequality I3 <= I1 + I2, got " +
                             number_text(p[0]) + ", " + number_text(p[1]) + ", " + number_text(p[2]) + " kg m^2");
}

Matrix3 inertia_tensor(const InputNode& node) {
  if (!node.has("inertia")) return Matrix3::Zero();
  const std::vector<double> v = node.numbers("inertia");
  if (v.size() != 3 && v.size() != 6)
    node.fail("inertia", "expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2), got " +
                             std::to_string(v.size()) + " values");
  for (int i = 0; i < 3; ++i)
    if (!(v[static_cast<size_t>(i)] >= 0.0))
      node.fail("inertia", "expected non-negative moments of inertia (kg m^2)");
  Matrix3 I = Matrix3::Zero();
  I.diagonal() << v[0], v[1], v[2];
  if (v.size() == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  check_principal_moments(node, I);
  return I;
}

RigidMass read_rigid_mass(const InputNode& node) {
  RigidMass m;
  m.name = node.text("name");
  m.properties.mass = node.positive("mass", "mass, kg");
  if (m.properties.mass > max_mass) node.fail("mass", "expected a mass up to 1e10 kg, got " + number_text(m.properties.mass));
  m.properties.centre_of_gravity = node.vector3("cog");
  m.properties.inertia_about_cog = inertia_tensor(node);
  node.reject_unknown_keys();
  return m;
}

void read_rigid_masses(const InputNode& section, const std::string& key, std::vector<RigidMass>& out) {
  if (!section.has(key)) return;
  for (const InputNode& item : section.sequence(key)) out.push_back(read_rigid_mass(item));
}

// Whether a member carries the axial Froude-Krylov load: as the member says, else as the model's
// hydro.axial_froude_krylov says for slender members (braces, pontoons: the paper's "DynPre"); vertical
// members and heave plates always do, since their axial pressure is the bottom and plate pressure that the
// paper's model has with and without DynPre (Eq. 3's p_b, p_t).
bool default_axial_froude_krylov(const Member& m, bool global) {
  const Vector3 axis = (m.end_b - m.end_a).normalized();
  const bool vertical = std::abs(axis.z()) >= std::cos(10.0 * degree);
  return global || vertical || m.heave_plate.has_value();
}

bool axial_froude_krylov(const InputNode& node, const Member& m, bool global) {
  if (node.has("axial_froude_krylov")) return node.boolean("axial_froude_krylov");
  return default_axial_froude_krylov(m, global);
}

std::optional<HeavePlate> read_heave_plate(const InputNode& node) {
  const auto plate = node.optional_child("heave_plate");
  if (!plate) return std::nullopt;
  HeavePlate p;
  if (plate->has("Cmz")) p.added_mass = plate->positive("Cmz", "heave-plate inertia coefficient C_Mz");
  p.drag = plate->non_negative("Cdz", 4.8, "heave-plate axial drag coefficient C_dz");
  plate->reject_unknown_keys();
  return p;
}

std::vector<Member> read_member(const InputNode& node, bool global_axial_froude_krylov) {
  Member m;
  m.name = node.text("name");
  m.end_a = node.vector3("rA");
  m.end_b = node.vector3("rB");
  if ((m.end_b - m.end_a).norm() <= 0.0) node.fail("rB", "expected an end point different from rA");
  m.stations = node.numbers("stations");
  const size_t n = m.stations.size();
  if (n < 2) node.fail("stations", "expected at least two station positions");
  for (size_t i = 1; i < n; ++i)
    if (m.stations[i] < m.stations[i - 1])
      node.fail("stations", "expected non-decreasing station positions");
  if (!(m.stations.back() > m.stations.front()))
    node.fail("stations", "expected the last station beyond the first");
  if (node.is_sequence("d")) {
    m.diameters = node.numbers("d", n);
  } else {
    m.diameters.assign(n, node.number("d"));
  }
  for (size_t i = 0; i < n; ++i)
    if (!(m.diameters[i] > 0.0))
      node.fail("d", "expected positive diameters (m), got " + number_text(m.diameters[i]) + " at station " +
                         std::to_string(i));
  m.added_mass = station_values(node, "Ca", n, 1.0);
  m.drag = station_values(node, "Cd", n, 0.6);
  m.end_added_mass = station_values(node, "CaEnd", n, 0.0);
  m.end_drag = station_values(node, "CdEnd", n, 0.0);
  m.end_rotational_added_mass = station_values(node, "CaEndRot", n, 0.0);
  m.max_strip_length = node.positive("dlsMax", 1.0, "maximum strip length, m");
  m.heave_plate = read_heave_plate(node);
  m.axial_froude_krylov = axial_froude_krylov(node, m, global_axial_froude_krylov);
  m.potential_flow = node.boolean("potential_flow", false);
  const std::vector<double> heading_list = headings(node, "heading");
  node.reject_unknown_keys();
  if (const std::string problem = validate(m); !problem.empty()) {
    const size_t colon = problem.find(':');
    node.fail(problem.substr(0, colon), problem.substr(colon + 2));
  }

  std::vector<Member> out;
  for (size_t k = 0; k < heading_list.size(); ++k) {
    Member copy = rotated_about_z(m, heading_list[k]);
    if (heading_list.size() > 1) copy.name += "_" + std::to_string(k + 1);
    if (copy.end_a.z() >= 0.0 && copy.end_b.z() >= 0.0)
      node.fail("rA", "the member lies entirely above the still water level (both ends at z >= 0): members carry "
                      "only hydrodynamic loads, so remove it (its mass belongs in rigid_masses) or check the sign of z");
    out.push_back(std::move(copy));
  }
  return out;
}

// "; mooring.points from base.yaml" when a list that a name refers to came from another source than the
// reference (an extends chain or --set may replace the list alone), else "".
std::string defined_in(const InputNode& section, const std::string& list, const std::string& reference_source) {
  const std::string source = section.source(list);
  return source == reference_source ? "" : "; " + section.path() + "." + list + " from " + source;
}

Matrix6 matrix6(const InputNode& node, const std::string& key) {
  Matrix6 M = Matrix6::Zero();
  if (!node.has(key)) return M;
  const std::vector<InputNode> rows = node.sequence(key);
  if (rows.size() == 6 && !rows.empty()) {
    for (size_t i = 0; i < 6; ++i) {
      const std::vector<InputNode> cols = rows[i].items();
      if (cols.size() != 6) node.fail(key, "expected a 6 x 6 matrix (six rows of six numbers)");
      for (size_t j = 0; j < 6; ++j) M(static_cast<int>(i), static_cast<int>(j)) = cols[j].as_number();
    }
    if (!(M.cwiseAbs().maxCoeff() <= max_linear_coefficient))
      node.fail(key, "expected entries of magnitude up to 1e15 (N, m, rad, s)");
    return M;
  }
  node.fail(key, "expected a 6 x 6 matrix (six rows of six numbers) in SI units (N, m, rad, s)");
}

// A path in a model file is relative to the model file's folder.
std::string relative_to_model(const InputNode& node, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(node.file()).parent_path() / p).string();
}

// The file named by node.key, relative to the model file; a path that is not a readable regular file is an
// error of the model file at that key (the reader of the file itself then names the file and its line).
std::string existing_file(const InputNode& node, const std::string& key) {
  const std::string written = node.text(key);
  const std::string path = relative_to_model(node, written);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    node.fail(key, "expected the path of a file, got \"" + written + "\" (" +
                       (std::filesystem::exists(path, error) ? "not a regular file: " : "no such file: ") + path + ")");
  return path;
}

// A spectrum table: rows 'f S', f finite, >= 0 and strictly increasing, S finite and >= 0, some S > 0.
void read_spectrum_table(const InputNode& node, const std::string& file, WaveDescription& w) {
  for (const NumericRow& row : read_numeric_rows(file, "two numbers 'f S' (Hz, m^2/Hz)")) {
    const std::string where = file + ":" + std::to_string(row.line);
    if (row.values.size() != 2) throw InputError(where, "", "expected two numbers 'f S' (Hz, m^2/Hz)");
    const double f = row.values[0], S = row.values[1];
    if (!std::isfinite(f) || f < 0.0) throw InputError(where, "", "expected a finite frequency >= 0 (Hz)");
    if (!w.table_frequency.empty() && !(f > w.table_frequency.back()))
      throw InputError(where, "", "expected frequencies in strictly increasing order");
    if (!std::isfinite(S) || S < 0.0) throw InputError(where, "", "expected a finite spectral density >= 0 (m^2/Hz)");
    w.table_frequency.push_back(f);
    w.table_density.push_back(S);
  }
  if (w.table_frequency.size() < 2) node.fail("file", "expected at least two rows 'f S' in " + file);
  if (*std::max_element(w.table_density.begin(), w.table_density.end()) <= 0.0)
    node.fail("file", "expected a spectrum with some energy (every S is 0 in " + file + ")");
}

void read_irregular(const InputNode& node, WaveDescription& w) {
  w.spectrum = node.choice("spectrum", {"jonswap", "pierson_moskowitz", "table"}, "jonswap");
  if (w.spectrum == "table") {
    const std::string file = existing_file(node, "file");
    read_spectrum_table(node, file, w);
  } else {
    w.hs = node.positive("hs", "significant wave height Hs, m");
    w.tp = node.positive("tp", "peak period Tp, s");
    if (w.spectrum == "jonswap") w.gamma = node.number("gamma", 3.3);
    if (w.gamma < 1.0 || w.gamma > max_jonswap_gamma)
      node.fail("gamma", "expected a peak enhancement factor from 1 to 20 (DNV-RP-C205: typically 1 to 7), got " +
                             number_text(w.gamma));
    w.normalisation = node.choice("normalisation", {"hm0", "goda"}, "hm0");
  }
  w.components = node.integer("components", 200);
  if (w.components < 1 || w.components > 100000)
    node.fail("components", "expected 1 to 100000 wave components, got " + std::to_string(w.components));
  w.f_min = node.non_negative("f_min", 0.0, "lowest component frequency, Hz");
  w.f_max = node.non_negative("f_max", 0.0, "highest component frequency, Hz");
  if (w.f_max > 0.0 && w.f_max <= w.f_min) node.fail("f_max", "expected f_max above f_min");
  w.spacing = node.choice("spacing", {"equal", "equal_energy"}, "equal");
  w.jitter = node.number("jitter", 0.0);
  if (w.jitter < 0.0 || w.jitter > 1.0) node.fail("jitter", "expected a jitter between 0 and 1 (fraction of a bin)");
  w.seed = node.integer("seed", 1);
}

void read_record(const InputNode& node, WaveDescription& w) {
  const ElevationRecord record = read_elevation_file(existing_file(node, "file"));
  w.record_time = record.time;
  w.record_elevation = record.elevation;
  w.record_f_max = node.non_negative("f_max", 0.0, "highest frequency kept from the record, Hz");
}

constexpr const char* dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// One coordinate's radiation damping: a number, {table: file} (f in Hz, B) or {wamit: file.1, ulen: L}
// averaged over the band.
double radiation_damping_of(const InputNode& node, int dof, double rho, const RadiationDampingDescription& r,
                            std::string& source) {
  const std::string key = dof_names[dof];
  if (!node.is_map(key)) {
    const double b = node.non_negative(key, "radiation damping, kg/s or N m s/rad");
    source = "given";
    return b;
  }
  const InputNode spec = node.child(key);
  if (!(r.band_max > r.band_min)) node.fail("band", "expected [f1, f2] (Hz) with f1 < f2 to average a table over");
  std::vector<double> f, B;
  std::string file;
  if (spec.has("table")) {
    file = existing_file(spec, "table");
    const DampingTable t = read_damping_table(file);
    f = t.frequency;
    B = t.damping;
  } else {
    file = existing_file(spec, "wamit");
    const double ulen = spec.positive("ulen", 1.0, "WAMIT length scale ULEN, m");
    const auto series = read_wamit_1(file, rho, ulen);
    const auto it = series.find({dof + 1, dof + 1});
    if (it == series.end()) spec.fail("wamit", "expected the (" + std::to_string(dof + 1) + ", " + std::to_string(dof + 1) + ") pair in " + file);
    f = it->second.frequency;
    B = it->second.damping;
  }
  spec.reject_unknown_keys();
  try {
    const double b = band_average(f, B, r.band_min, r.band_max);
    source = "band average of " + file;
    return b;
  } catch (const std::invalid_argument& e) {
    node.fail(key, std::string("cannot average the table over the band: ") + e.what());
  }
}

// A WAMIT file named by `key`, relative to the model file; the key is named if the file does not exist.
std::string wamit_file(const InputNode& node, const std::string& key, const std::string& what) {
  const std::string file = relative_to_model(node, node.text(key));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) node.fail(key, "expected a WAMIT " + what + " file, not found: " + file);
  return file;
}

// platform.potential_flow (docs/model-file.md).
PotentialFlowDescription read_potential_flow(const InputNode& node, double rho, double g) {
  PotentialFlowDescription p;
  p.enabled = true;
  const double ulen = node.positive("length_scale", 1.0, "WAMIT length scale ULEN, m");
  p.radiation_file = wamit_file(node, "wamit_1", ".1 (added mass and damping)");
  p.radiation = read_radiation_coefficients(p.radiation_file, rho, ulen);
  if (!p.radiation.added_mass_infinite_frequency)
    node.fail("wamit_1", "expected the infinite-frequency rows (PER = 0) for every pair in " + p.radiation_file +
                             ": A_inf goes into the mass matrix");
  if (node.has("wamit_3")) {
    p.excitation_file = wamit_file(node, "wamit_3", ".3 (first-order excitation)");
    p.excitation = read_wamit_3(p.excitation_file, rho, g, ulen);
  }
  p.hydrostatics = node.has("hydrostatics") ? node.choice("hydrostatics", {"wamit", "members"}) : "wamit";
  if (p.hydrostatics == "wamit" && !node.has("wamit_hst"))
    node.fail("wamit_hst", "expected a WAMIT .hst file with hydrostatics: wamit");
  if (node.has("wamit_hst")) {  // read also with hydrostatics: members, for comparisons (check)
    p.hydrostatics_file = wamit_file(node, "wamit_hst", ".hst (hydrostatic stiffness)");
    p.hydrostatic_stiffness = read_wamit_hst(p.hydrostatics_file, rho, g, ulen);
  }
  if (p.hydrostatics == "wamit") {
    if (node.has("displaced_volume")) p.displaced_volume = node.positive("displaced_volume", "displaced volume V_0, m^3");
    if (node.has("centre_of_buoyancy")) p.centre_of_buoyancy = node.numbers("centre_of_buoyancy", 2);
  }
  p.memory = node.has("memory") ? node.choice("memory", {"state_space", "convolution", "none"}) : "state_space";
  p.all_members = node.boolean("all_members", false);
  p.pair_threshold = node.non_negative("pair_threshold", 1e-2, "share of sqrt(max B_ii max B_jj) that keeps a pair");
  if (const auto fit = node.optional_child("state_space")) {
    p.fit.tolerance = fit->positive("tolerance", p.fit.tolerance, "fit error, share of max |K|");
    p.fit.max_order = fit->integer("max_order", p.fit.max_order);
    if (p.fit.max_order < 1 || p.fit.max_order > 200) fit->fail("max_order", "expected an order from 1 to 200");
    p.fit.dt = fit->positive("dt", p.fit.dt, "kernel sample spacing, s");
    p.fit.duration = fit->positive("duration", p.fit.duration, "fitted kernel support, s");
    if (p.fit.duration / p.fit.dt < 4.0 * p.fit.max_order || p.fit.duration / p.fit.dt > 1e5)
      fit->fail("duration", "expected duration / dt between 4 max_order and 1e5 kernel samples");
    fit->reject_unknown_keys();
  }
  if (const auto conv = node.optional_child("convolution")) {
    p.convolution_dt = conv->positive("dt", p.convolution_dt, "kernel sample spacing, s");
    p.convolution_duration = conv->positive("duration", p.convolution_duration, "kernel support, s");
    if (p.convolution_duration / p.convolution_dt < 1.0 || p.convolution_duration / p.convolution_dt > 1e6)
      conv->fail("duration", "expected duration / dt between 1 and 1e6 kernel samples");
    conv->reject_unknown_keys();
  }
  node.reject_unknown_keys();
  return p;
}

RadiationDampingDescription read_radiation(const InputNode& node, double rho) {
  RadiationDampingDescription r;
  if (node.has("band")) {
    const std::vector<double> band = node.numbers("band", 2);
    r.band_min = band[0];
    r.band_max = band[1];
  }
  for (int i = 0; i < 6; ++i)
    if (node.has(dof_names[i])) r.damping[i] = radiation_damping_of(node, i, rho, r, r.source[static_cast<size_t>(i)]);
  node.reject_unknown_keys();
  return r;
}

RayleighDescription read_rayleigh(const InputNode& node) {
  RayleighDescription r;
  const std::vector<InputNode> modes = node.sequence("modes");
  if (modes.size() != 2) node.fail("modes", "expected two target modes {period, ratio}");
  r.enabled = true;
  r.period1 = modes[0].positive("period", "natural period of the first target mode, s");
  r.ratio1 = modes[0].non_negative("ratio", "damping ratio of the first target mode");
  r.period2 = modes[1].positive("period", "natural period of the second target mode, s");
  r.ratio2 = modes[1].non_negative("ratio", "damping ratio of the second target mode");
  for (const InputNode& m : modes) m.reject_unknown_keys();
  if (r.period1 == r.period2) node.fail("modes", "expected two different periods");
  node.reject_unknown_keys();
  return r;
}

EnvironmentDescription read_environment(const InputNode& node) {
  EnvironmentDescription env;
  env.depth = node.positive("depth", "water depth, m");
  env.rho = node.positive("rho", 1025.0, "water density, kg/m^3");
  env.g = node.positive("g", 9.80665, "gravitational acceleration, m/s^2");
  if (const auto waves = node.optional_child("waves")) {
    WaveDescription& w = env.waves;
    w.type = waves->choice("type", {"still", "regular", "irregular", "record"});
    if (w.type == "regular") {
      w.height = waves->positive("height", "wave height H, m");
      w.period = waves->positive("period", "wave period T, s");
      w.phase = waves->number("phase", 0.0) * degree;
    }
    if (w.type != "still") w.heading = waves->number("heading", 0.0) * degree;
    if (w.type == "irregular") read_irregular(*waves, w);
    if (w.type == "record") read_record(*waves, w);
    w.wheeler_stretching = waves->boolean("wheeler_stretching", true);
    w.kinematics = waves->choice("kinematics", {"series", "direct"}, "series");
    w.ramp_time = waves->non_negative("ramp_time", 0.0, "ramp-in time, s");
    waves->reject_unknown_keys();
  }
  if (const auto current = node.optional_child("current")) {
    CurrentDescription& c = env.current;
    c.type = current->choice("type", {"none", "uniform", "power_law"});
    if (c.type != "none") {
      c.speed = current->non_negative("speed", "current speed at the surface, m/s");
      c.heading = current->number("heading", 0.0) * degree;
    }
    if (c.type == "power_law") c.exponent = current->positive("exponent", 1.0 / 7.0, "power-law exponent");
    current->reject_unknown_keys();
  }
  node.reject_unknown_keys();
  return env;
}

template <class Item>
int find_by_name(const std::vector<Item>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class Item>
std::vector<std::string> names_of(const std::vector<Item>& items) {
  std::vector<std::string> out;
  for (const auto& i : items) out.push_back(i.name);
  return out;
}

// A MoorDyn value that the model file's environment overrides: a note when the two differ.
void note_option(ModelDescription& model, const MoorDynFile& f, const std::optional<MoorDynOption>& option,
                 const std::string& name, const std::string& key, double value, const std::string& unit) {
  if (!option || std::abs(option->value - value) <= 1e-9 * std::abs(value)) return;
  model.notes.push_back(f.where(option->line) + ": " + name + " " + number_text(option->value) + " " + unit +
                        " differs from environment." + key + " " + number_text(value) + " " + unit +
                        ": floatdyn uses environment." + key);
}

// mooring.moordyn_file: the line types, points and lines of a MoorDyn input file (src/io/moordyn_file.hpp), in
// place of the model file's own lists. Errors in them name the MoorDyn file and line (model.origins).
void read_moordyn_mooring(const InputNode& node, ModelDescription& model, MooringDescription& m) {
  // An overlay on a base model with its own lists empties them (`lines: []`): extends merges maps, not lists.
  for (const std::string key : {"line_types", "points", "lines"})
    if (node.has(key) && !(node.is_sequence(key) && node.sequence(key).empty()))
      node.fail_with(key, "moordyn_file", "expected either moordyn_file or mooring." + key + ", not both (an empty list "
                                          "[] is allowed, to replace a base model's)");
  const std::string file = existing_file(node, "moordyn_file");
  const MoorDynFile f = read_moordyn_file(file);
  m.line_types = f.line_types;
  m.points = f.points;
  m.lines = f.lines;
  for (size_t i = 0; i < f.line_types.size(); ++i)
    model.origins.replace("mooring.line_types." + f.line_types[i].name, f.where(f.line_type_rows[i]));
  for (size_t i = 0; i < f.points.size(); ++i)
    model.origins.replace("mooring.points." + f.points[i].name, f.where(f.point_rows[i]));
  for (size_t i = 0; i < f.lines.size(); ++i)
    model.origins.replace("mooring.lines[" + std::to_string(i) + "]", f.where(f.line_rows[i]));
  const EnvironmentDescription& env = model.environment;
  note_option(model, f, f.depth, "WtrDpth", "depth", env.depth, "m");
  note_option(model, f, f.rho, "rho", "rho", env.rho, "kg/m^3");
  note_option(model, f, f.g, "g", "g", env.g, "m/s^2");
  if (!f.ignored_options.empty())
    model.notes.push_back(file + ": MoorDyn options ignored (floatdyn's own integrator, statics and seabed settings "
                                 "apply): " + joined(f.ignored_options));
  if (f.output_channels > 0 || f.line_output_flags > 0)
    model.notes.push_back(file + ": MoorDyn's output requests ignored (" + std::to_string(f.output_channels) +
                          " OUTPUTS channels, " + std::to_string(f.line_output_flags) +
                          " lines with output flags): floatdyn writes line tensions and motions itself");
}

// mooring.seabed.friction: {model: regularised} or {model: stick_slip, stick_displacement: d_s (m),
// damping_ratio: 1, slip_velocity: 1e-4 (m/s)}; stick-slip needs contact: penalty.
void read_seabed_friction(const InputNode& node, SeabedDescription& seabed) {
  seabed.friction_model = node.choice("model", {"regularised", "stick_slip"}, "regularised");
  if (seabed.friction_model == "stick_slip") {
    if (seabed.contact != "penalty")
      node.fail("model", "expected mooring.seabed.contact: penalty with stick_slip friction, got " + seabed.contact);
    seabed.stick_displacement = node.positive("stick_displacement", "stick displacement, m");
    if (!(seabed.stick_displacement <= 10.0))
      node.fail("stick_displacement", "expected a stick displacement of at most 10 m");
    seabed.stick_damping_ratio = node.non_negative("damping_ratio", 1.0, "damping ratio of the bristle");
    if (!(seabed.stick_damping_ratio <= 10.0)) node.fail("damping_ratio", "expected a damping ratio of at most 10");
    seabed.slip_velocity = node.positive("slip_velocity", 1e-4, "slip velocity of the ramp, m/s");
    if (!(seabed.slip_velocity <= 1.0)) node.fail("slip_velocity", "expected a slip velocity of at most 1 m/s");
  }
  node.reject_unknown_keys();
}

// mooring.lines[i].segments: the segments after the line's first, each joined to the one before at a free point
// with a point mass and a displaced volume (a clump weight or a buoy); the dynamic model only (the builder refuses
// them on a catenary).
std::vector<LineSegmentDescription> read_line_segments(const InputNode& line, const MooringDescription& m) {
  std::vector<LineSegmentDescription> out;
  for (const InputNode& s : line.sequence("segments")) {
    LineSegmentDescription d;
    d.joint = s.text("joint", line.text("name") + "_joint" + std::to_string(out.size() + 1));
    d.joint_mass = s.non_negative("joint_mass", 0.0, "point mass at the joint, kg");
    d.joint_volume = s.non_negative("joint_volume", 0.0, "displaced volume at the joint, m^3");
    d.type = s.text("type");
    d.length = s.positive("length", "unstretched segment length, m");
    d.elements = s.integer("elements", 50);
    if (d.elements < 2 || d.elements > max_line_elements)
      s.fail("elements", "expected 2 to 100000 truss elements, got " + std::to_string(d.elements));
    d.line_type_index = find_by_name(m.line_types, d.type);
    if (d.line_type_index < 0)
      s.fail("type", "unknown line type \"" + d.type + "\" (defined: " + joined(names_of(m.line_types)) + ")");
    s.reject_unknown_keys();
    out.push_back(d);
  }
  if (out.empty()) line.fail("segments", "expected at least one further segment (or no segments key)");
  return out;
}

MooringDescription read_mooring(const InputNode& node, ModelDescription& model) {
  MooringDescription m;
  m.model = node.choice("model", {"quasi-static", "dynamic"}, "quasi-static");
  const bool dynamic = m.model == "dynamic";
  if (dynamic) {
    m.mass = node.choice("mass", {"lumped", "consistent"}, "lumped");
    if (const auto seabed = node.optional_child("seabed")) {
      m.seabed.contact = seabed->choice("contact", {"penalty", "constraint", "none"}, "penalty");
      m.seabed.penetration = seabed->non_negative("penetration", 0.0, "static penetration of a resting line, m");
      m.seabed.damping_ratio = seabed->non_negative("damping_ratio", 1.0, "damping ratio on the penalty spring");
      m.seabed.friction_velocity = seabed->positive("friction_velocity", 0.01, "friction regularisation speed, m/s");
      if (const auto friction = seabed->optional_child("friction")) read_seabed_friction(*friction, m.seabed);
      if (const auto plane = seabed->optional_child("plane")) {
        m.seabed.sloped = true;
        m.seabed.point = plane->vector3("point");
        m.seabed.normal = plane->vector3("normal");
        if (!(m.seabed.normal.norm() > 0.0) || !(m.seabed.normal.z() > 0.0))
          plane->fail("normal", "expected a normal pointing up into the water (z > 0)");
        m.seabed.normal.normalize();
        plane->reject_unknown_keys();
      }
      seabed->reject_unknown_keys();
    }
  }
  if (node.has("moordyn_file")) {
    read_moordyn_mooring(node, model, m);
    node.reject_unknown_keys();
    return m;
  }
  for (const InputNode& t : node.sequence("line_types")) {
    LineTypeDescription lt;
    lt.name = t.text("name");
    lt.diameter = t.positive("diameter", "volume-equivalent diameter, m");
    lt.mass_per_length = t.positive("mass_per_length", "mass per unit length in air, kg/m");
    lt.axial_stiffness = t.positive("EA", "axial stiffness EA, N");
    if (lt.axial_stiffness > max_axial_stiffness)
      t.fail("EA", "expected an axial stiffness up to 1e13 N, got " + number_text(lt.axial_stiffness));
    if (lt.mass_per_length > max_mass_per_length)
      t.fail("mass_per_length", "expected up to 1e5 kg/m, got " + number_text(lt.mass_per_length));
    if (lt.diameter > max_line_diameter)
      t.fail("diameter", "expected a line diameter up to 10 m, got " + number_text(lt.diameter));
    lt.seabed_friction = t.non_negative("seabed_friction", 0.0, "seabed friction coefficient CB");
    // BA >= 0 in N s, or MoorDyn's -zeta (fraction of critical damping of the element's axial mode). The bound
    // on zeta catches a BA in N s written with the wrong sign. A quasi-static mooring accepts it and has no use
    // for it (a catenary has no axial dynamics), so that one deck serves both mooring models.
    lt.axial_damping = t.number("axial_damping", 0.0);
    if (lt.axial_damping < -max_axial_damping_ratio)
      t.fail("axial_damping", "expected an axial damping BA >= 0 N s, or -zeta with a damping ratio 0 < zeta <= " +
                                  number_text(max_axial_damping_ratio) +
                                  " of the element's axial mode, got " + number_text(lt.axial_damping));
    if (dynamic) {
      lt.added_mass_normal = t.non_negative("Can", 1.0, "normal added-mass coefficient");
      lt.added_mass_tangential = t.non_negative("Cat", 0.0, "tangential added-mass coefficient");
      lt.drag_normal = t.non_negative("Cdn", 1.2, "normal drag coefficient");
      lt.drag_tangential = t.non_negative("Cdt", 0.0, "tangential drag coefficient");
      lt.friction_axial = t.non_negative("friction_axial", lt.seabed_friction, "axial seabed friction coefficient");
      lt.friction_transverse =
          t.non_negative("friction_transverse", lt.seabed_friction, "transverse seabed friction coefficient");
      // A line type with EI > 0 makes beam lines (models/mooring/beam_line.hpp); EI = 0 a truss line.
      lt.bending_stiffness = t.non_negative("EI", 0.0, "bending stiffness EI, N m^2");
      if (t.has("GJ")) {
        if (lt.bending_stiffness == 0.0) t.fail("GJ", "expected GJ only on a line type with EI > 0 (a beam line)");
        lt.torsional_stiffness = t.positive("GJ", "torsional stiffness GJ, N m^2");
      }
    } else if (t.has("EI") || t.has("GJ")) {
      t.fail(t.has("EI") ? "EI" : "GJ",
             "expected no bending stiffness on a quasi-static mooring (EI and GJ make beam lines, which need "
             "mooring.model: dynamic)");
    }
    t.reject_unknown_keys();
    if (find_by_name(m.line_types, lt.name) >= 0) t.fail("name", "expected a unique line type name");
    m.line_types.push_back(lt);
  }
  for (const InputNode& p : node.sequence("points")) {
    MooringPointDescription pt;
    pt.name = p.text("name");
    pt.type = p.choice("type", {"fixed", "body"});
    pt.position = p.vector3("position");
    p.reject_unknown_keys();
    if (find_by_name(m.points, pt.name) >= 0) p.fail("name", "expected a unique point name");
    m.points.push_back(pt);
  }
  for (const InputNode& l : node.sequence("lines")) {
    MooringLineDescription line;
    line.name = l.text("name");
    line.type = l.text("type");
    line.length = l.positive("length", "unstretched line length, m");
    line.anchor = l.text("anchor");
    line.fairlead = l.text("fairlead");
    if (dynamic) {
      line.elements = l.integer("elements", 50);
      if (line.elements < 2 || line.elements > max_line_elements)
        l.fail("elements", "expected 2 to 100000 truss elements, got " + std::to_string(line.elements));
    }
    if (l.has("segments")) line.segments = read_line_segments(l, m);
    line.anchor_end = l.choice("anchor_end", {"pinned", "clamped", "free"}, "pinned");
    line.fairlead_end = l.choice("fairlead_end", {"pinned", "clamped"}, "pinned");
    l.reject_unknown_keys();
    line.line_type_index = find_by_name(m.line_types, line.type);
    if (line.line_type_index < 0)
      l.fail("type", "unknown line type \"" + line.type + "\" (defined: " + joined(names_of(m.line_types)) +
                         defined_in(node, "line_types", l.source("type")) + ")");
    line.anchor_index = find_by_name(m.points, line.anchor);
    if (line.anchor_index < 0)
      l.fail("anchor", "unknown point \"" + line.anchor + "\" (defined: " + joined(names_of(m.points)) +
                           defined_in(node, "points", l.source("anchor")) + ")");
    if (m.points[static_cast<size_t>(line.anchor_index)].type != "fixed")
      l.fail("anchor", "expected a point of type fixed, got \"" + line.anchor + "\" of type body");
    line.fairlead_index = find_by_name(m.points, line.fairlead);
    if (line.fairlead_index < 0)
      l.fail("fairlead", "unknown point \"" + line.fairlead + "\" (defined: " + joined(names_of(m.points)) +
                           defined_in(node, "points", l.source("fairlead")) + ")");
    if (m.points[static_cast<size_t>(line.fairlead_index)].type != "body")
      l.fail("fairlead", "expected a point of type body, got \"" + line.fairlead + "\" of type fixed");
    if (find_by_name(m.lines, line.name) >= 0) l.fail("name", "expected a unique line name");
    const bool beam_line = dynamic && line.segments.empty() &&
                           m.line_types[static_cast<size_t>(line.line_type_index)].bending_stiffness > 0.0;
    for (const char* end : {"anchor_end", "fairlead_end"})
      if ((std::string(end) == "anchor_end" ? line.anchor_end : line.fairlead_end) == "clamped" && !beam_line)
        l.fail(end, "expected pinned: only a dynamic beam line of one segment (a line type with EI > 0) can be "
                    "clamped; a truss or catenary line carries no moment");
    if (line.anchor_end == "free" && !dynamic)
      l.fail("anchor_end", "expected pinned or clamped: a free end needs a dynamic line (mooring.model: dynamic); a "
                           "quasi-static catenary ends at its anchor");
    if (line.anchor_end == "free" && beam_line && line.fairlead_end != "clamped")
      l.fail("anchor_end", "expected fairlead_end: clamped with a free end on a beam line (a line type with EI > 0): "
                           "with both ends free to turn nothing holds its twist");
    m.lines.push_back(line);
  }
  node.reject_unknown_keys();
  return m;
}

// platform.raft_file: the members of a RAFT design file as floatdyn members, and their shells, caps and ballast as
// rigid masses (src/io/raft_file.hpp), added to the platform's own rigid_masses. The model file's `members` must
// then be absent or empty (an overlay on a base model empties the base's list: `members: []`).
// A design file's members, rigid masses and notes added to the model; the model file's `members` (from a design
// file given at `key`) must be absent or [].
void add_design(const InputNode& platform, const std::string& key, const std::vector<Member>& members,
                const std::vector<RigidMass>& masses, const std::vector<std::string>& notes, ModelDescription& model) {
  if (platform.has("members") && !(platform.is_sequence("members") && platform.sequence("members").empty()))
    platform.fail_with("members", key, "expected either " + key + " or platform.members, not both (an empty list [] "
                                       "is allowed, to replace a base model's)");
  for (Member m : members) {
    m.axial_froude_krylov = default_axial_froude_krylov(m, model.hydro.axial_froude_krylov);
    model.members.push_back(std::move(m));
  }
  model.masses.insert(model.masses.end(), masses.begin(), masses.end());
  model.notes.insert(model.notes.end(), notes.begin(), notes.end());
}

void read_raft_platform(const InputNode& platform, ModelDescription& model) {
  const RaftPlatform raft = read_raft_file(existing_file(platform, "raft_file"));
  add_design(platform, "raft_file", raft.members, raft.masses, raft.notes, model);
  if (model.masses.empty()) platform.fail("raft_file", "expected members with mass (t, rho_shell, ballast) in the design");
}

// platform.ballast_trim of a windIO platform: how much of its variable (seawater) ballast it holds.
struct BallastTrim {
  InputNode platform;
  std::optional<double> turbine_mass;  // kg; else the model's turbine.rigid_masses
  double mooring_vertical_load = 0.0;  // N, the mooring's downward pull at the design position
  bool mooring_from_catenary = false;  // mooring_vertical_load: catenary, the model's lines at rest
  std::vector<BallastCompartment> compartments;
};

// platform.windio_file: the floating platform of a windIO turbine file (src/io/windio_file.hpp) as floatdyn members
// and rigid masses, added to the platform's rigid_masses; `members` must then be absent or []. Its variable ballast
// is trimmed later (trim_variable_ballast), once the turbine's masses are known, when ballast_trim is given.
std::optional<BallastTrim> read_windio_platform(const InputNode& platform, ModelDescription& model) {
  if (platform.has("raft_file")) platform.fail_with("raft_file", "windio_file", "expected one platform design file");
  const WindioPlatform windio = read_windio_file(existing_file(platform, "windio_file"));
  add_design(platform, "windio_file", windio.members, windio.masses, windio.notes, model);
  const auto trim = platform.optional_child("ballast_trim");
  if (!trim) {
    if (!windio.variable_ballast.empty())
      model.notes.push_back(model.file + ": platform.windio_file: the variable ballast (variable_flag: true) is left "
                                         "empty (give platform.ballast_trim to fill it)");
    return std::nullopt;
  }
  if (windio.variable_ballast.empty())
    platform.fail("ballast_trim", "expected a design with variable ballast (variable_flag: true) to trim");
  BallastTrim out{platform, std::nullopt, 0.0, false, windio.variable_ballast};
  if (trim->has("turbine_mass")) out.turbine_mass = trim->non_negative("turbine_mass", "turbine mass, kg");
  if (trim->has("mooring_vertical_load") && !trim->is_sequence("mooring_vertical_load") &&
      !trim->is_map("mooring_vertical_load") && trim->text("mooring_vertical_load") == "catenary")
    out.mooring_from_catenary = true;
  else
    out.mooring_vertical_load = trim->non_negative("mooring_vertical_load", 0.0, "mooring's downward pull, N, or catenary");
  trim->reject_unknown_keys();
  return out;
}

// The downward pull of the model's lines on the platform at rest (N): the sum of the fairlead tensions' vertical
// components V of each line's elastic catenary (models/mooring/catenary.hpp) from its anchor to its fairlead, with
// the weight in water (m - rho pi d^2 / 4) g of its type.
double catenary_pull_at_rest(const InputNode& platform, const ModelDescription& model) {
  double pull = 0.0;
  const MooringDescription& m = model.mooring;
  for (const MooringLineDescription& l : m.lines) {
    const LineTypeDescription& d = m.line_types[static_cast<std::size_t>(l.line_type_index)];
    LineType type;
    type.diameter = d.diameter;
    type.mass_per_length = d.mass_per_length;
    const CatenaryLine line{l.length, d.axial_stiffness, type.weight_in_water(model.environment.rho, model.environment.g),
                            d.seabed_friction};
    const Vector3 span = m.points[static_cast<std::size_t>(l.fairlead_index)].position -
                         m.points[static_cast<std::size_t>(l.anchor_index)].position;
    try {
      pull += solve_catenary(line, std::hypot(span.x(), span.y()), span.z()).fairlead_v;
    } catch (const std::exception& e) {
      platform.fail("ballast_trim", "mooring_vertical_load: catenary: line " + l.name + " has no catenary at rest (" +
                                        e.what() + ")");
    }
  }
  if (m.lines.empty()) platform.fail("ballast_trim", "mooring_vertical_load: catenary needs mooring.lines");
  return pull;
}

// The variable ballast that floats the model at its design position (WISDEM's trim, floating_system.py):
// rho V = m_platform + m_turbine + F_mooring / g, V the members' volume below z = 0 at rest, m_platform every rigid
// mass before the turbine's, m_turbine the stated turbine_mass or the turbine.rigid_masses; the seawater
// (density rho) V_b = V - (m_platform + m_turbine + F_mooring / g) / rho is shared among the compartments in
// proportion to their capacities.
void trim_variable_ballast(const BallastTrim& trim, std::size_t turbine_masses_from, ModelDescription& model) {
  const double rho = model.environment.rho, g = model.environment.g;
  double volume = 0.0, platform = 0.0, turbine = 0.0, capacity = 0.0;
  for (const Member& m : model.members) volume += volume_below_still_water(m);
  for (std::size_t i = 0; i < model.masses.size(); ++i)
    (i < turbine_masses_from ? platform : turbine) += model.masses[i].properties.mass;
  if (trim.turbine_mass) turbine = *trim.turbine_mass;
  const double mooring = trim.mooring_from_catenary ? catenary_pull_at_rest(trim.platform, model) : trim.mooring_vertical_load;
  for (const BallastCompartment& c : trim.compartments) capacity += c.capacity();
  const double ballast = volume - (platform + turbine + mooring / g) / rho;
  const std::string balance = "displaced " + number_text(rho * volume) + " kg, platform " + number_text(platform) +
                              " kg, turbine " + number_text(turbine) + " kg, mooring " +
                              number_text(mooring / g) + " kg";
  if (ballast < 0.0)
    trim.platform.fail("ballast_trim", "expected a platform lighter than its buoyancy, nothing is left for the variable "
                                   "ballast (" + balance + ")");
  if (ballast > capacity * (1.0 + 1e-9))
    trim.platform.fail("ballast_trim", "expected a variable ballast within its compartments' " + number_text(capacity) +
                                       " m^3, it would need " + number_text(ballast) + " m^3 (" + balance + ")");
  const std::vector<RigidMass> masses = shared_ballast(trim.compartments, rho, ballast);
  model.masses.insert(model.masses.end(), masses.begin(), masses.end());
  model.notes.push_back(model.file + ": platform.ballast_trim: " + number_text(ballast) + " m^3 of seawater (" +
                        number_text(rho * ballast) + " kg, " + number_text(100.0 * ballast / capacity) +
                        " % of the variable ballast's capacity) floats the model at its design position (" + balance +
                        ")");
}

Vector6 pose(const InputNode& node, const std::string& key) {
  const std::vector<double> v = node.numbers(key, 6);
  Vector6 out;
  for (int i = 0; i < 6; ++i) out[i] = v[static_cast<size_t>(i)] * (i < 3 ? 1.0 : degree);
  return out;
}

bool is_multiple(double value, double step) {
  const double n = std::round(value / step);
  return n >= 1.0 && std::abs(value - n * step) <= 1e-9 * step * std::max(1.0, n);
}

// Modified-Newton keys of simulation.newmark and simulation.hht, defaulting to what n holds.
void read_jacobian_reuse(const InputNode& node, NewmarkDescription& n) {
  n.jacobian_reuse = node.boolean("jacobian_reuse", n.jacobian_reuse);
  n.jacobian_max_rate = node.positive("jacobian_max_rate", n.jacobian_max_rate, "Newton rate that re-forms J");
  if (n.jacobian_max_rate > 0.5) node.fail("jacobian_max_rate", "expected a rate in (0, 0.5]");
  n.jacobian_max_age = node.integer("jacobian_max_age", n.jacobian_max_age);
  if (n.jacobian_max_age < 1) node.fail("jacobian_max_age", "expected at least 1 (steps)");
  n.carry_newton_rate = node.boolean("carry_newton_rate", n.carry_newton_rate);
}

AdaptiveDescription read_adaptive(const InputNode& node, bool ida) {
  AdaptiveDescription a;
  a.rtol = node.positive("rtol", 1e-6, "relative tolerance");
  a.length_scale = node.positive("length_scale", 1.0, "length scale of the absolute tolerance, m");
  a.angle_scale = node.positive("angle_scale", 0.01, "angle scale of the absolute tolerance, rad");
  a.max_order = node.integer("max_order", 5);
  if (a.max_order < 1 || a.max_order > 5) node.fail("max_order", "expected a BDF order from 1 to 5");
  a.max_step = node.non_negative("max_step", 0.0, "largest step, s (0: no limit)");
  if (ida) a.linear_solver = node.choice("linear_solver", {"reduced", "full"}, "reduced");
  a.nonlinear_convergence = node.non_negative("nonlinear_convergence", 0.0, "Newton convergence coefficient");
  if (!ida) a.carry_acceleration_rate = node.boolean("carry_acceleration_rate", true);
  if (!ida) a.extrapolate_acceleration_guess = node.boolean("extrapolate_acceleration_guess", true);
  if (ida) {
    a.jacobian_cj_change = node.positive("jacobian_cj_change", 0.5, "relative change of c_j that re-forms J");
    if (a.jacobian_cj_change >= 1.0) node.fail("jacobian_cj_change", "expected a fraction in (0, 1)");
  }
  node.reject_unknown_keys();
  return a;
}

// simulation.esdirk: the tolerances of read_adaptive's, the table, the step limit and Newton's fraction.
AdaptiveDescription read_esdirk(const InputNode& node) {
  AdaptiveDescription a;
  a.rtol = node.positive("rtol", 1e-6, "relative tolerance");
  a.length_scale = node.positive("length_scale", 1.0, "length scale of the absolute tolerance, m");
  a.angle_scale = node.positive("angle_scale", 0.01, "angle scale of the absolute tolerance, rad");
  a.method = node.choice("method", {"ESDIRK547L2SA2", "ESDIRK547L2SA", "ESDIRK437L2SA", "ESDIRK436L2SA",
                                    "ESDIRK43I6L2SA", "QESDIRK436L2SA", "ESDIRK325L2SA", "ESDIRK324L2SA"},
                         "ESDIRK547L2SA2");
  a.max_step = node.non_negative("max_step", 0.0, "largest step, s (0: no limit)");
  a.nonlinear_convergence = node.non_negative("nonlinear_convergence", 0.0, "Newton convergence coefficient");
  node.reject_unknown_keys();
  return a;
}

PrescribedMotionDescription read_prescribed(const InputNode& node) {
  PrescribedMotionDescription p;
  p.type = node.choice("type", {"harmonic", "table"});
  if (p.type == "harmonic") {
    p.amplitude = node.vector3("amplitude");
    p.period = node.positive("period", "period of the prescribed motion, s");
    p.phase = node.number("phase", 0.0) * degree;
    p.ramp_time = node.non_negative("ramp_time", 0.0, "ramp-in time, s");
  } else {
    const std::string file = existing_file(node, "file");
    for (const NumericRow& row : read_numeric_rows(file, "four numbers 't x y z' (s, m, m, m)")) {
      if (row.values.size() != 4)
        throw InputError(file + ":" + std::to_string(row.line), "", "expected four numbers 't x y z' (s, m, m, m)");
      if (!p.times.empty() && !(row.values[0] > p.times.back()))
        throw InputError(file + ":" + std::to_string(row.line), "", "expected increasing times");
      p.times.push_back(row.values[0]);
      p.offsets.emplace_back(row.values[1], row.values[2], row.values[3]);
    }
    if (p.times.size() < 2) node.fail("file", "expected at least two rows 't x y z' in " + file);
    if (p.times.front() > 0.0)
      node.fail("file", "expected the motion table to start at t <= 0 (the run starts at t = 0), got t = " +
                            number_text(p.times.front()) + " s in " + file);
  }
  node.reject_unknown_keys();
  return p;
}

SimulationDescription read_simulation(const InputNode& node) {
  SimulationDescription s;
  s.integrator = node.choice("integrator", {"newmark", "hht", "ida", "cvode", "esdirk"}, "newmark");
  const bool fixed_step = s.integrator == "newmark" || s.integrator == "hht";
  s.direct_solver = node.choice("direct_solver", {"auto", "klu"}, "auto");
  s.duration = node.positive("duration", "simulated duration, s");
  if (fixed_step) {
    s.dt = node.positive("dt", "time step, s");
    if (!(s.duration / s.dt <= max_time_steps))
      node.fail_with("dt", "duration", "expected at most 1e9 time steps over simulation.duration = " +
                                           number_text(s.duration) + " s, got dt = " + number_text(s.dt) + " s");
    s.output_dt = node.positive("output_dt", s.dt, "output interval, s");
    if (!is_multiple(s.output_dt, s.dt))
      node.fail("output_dt", "expected a multiple of simulation.dt = " + number_text(s.dt) + " s");
  } else {
    s.dt = node.non_negative("dt", 0.0, "first time step, s (0: the integrator's estimate)");
    s.output_dt = node.positive("output_dt", "output interval, s");
  }
  if (!(s.duration / s.output_dt <= max_output_rows))
    node.fail_with("output_dt", "duration", "expected at most 1e8 output rows over simulation.duration = " +
                                                number_text(s.duration) + " s, got output_dt = " +
                                                number_text(s.output_dt) + " s");
  if (!is_multiple(s.duration, s.output_dt))
    node.fail("duration", "expected a multiple of simulation.output_dt = " + number_text(s.output_dt) + " s");
  if (const auto nm = node.optional_child("newmark")) {
    s.newmark.beta = nm->positive("beta", 0.25, "Newmark beta");
    s.newmark.gamma = nm->positive("gamma", 0.5, "Newmark gamma");
    if (s.newmark.gamma < 0.5) nm->fail("gamma", "expected gamma >= 1/2 (unconditional stability needs it)");
    if (s.newmark.beta < s.newmark.gamma / 2.0 - 1e-12)
      nm->fail("beta", "expected beta >= gamma / 2 for an implicit, unconditionally stable scheme");
    s.newmark.newton_tolerance = nm->positive("newton_tolerance", 1e-10, "Newton tolerance");
    s.newmark.max_newton_iterations = nm->integer("max_newton_iterations", 25);
    if (s.newmark.max_newton_iterations < 1) nm->fail("max_newton_iterations", "expected at least 1");
    read_jacobian_reuse(*nm, s.newmark);
    nm->reject_unknown_keys();
  }
  if (const auto hht = node.optional_child("hht")) {
    s.newmark.alpha = hht->number("alpha", -0.1);
    if (s.newmark.alpha < -1.0 / 3.0 || s.newmark.alpha > 0.0)
      hht->fail("alpha", "expected alpha in [-1/3, 0]");
    s.newmark.newton_tolerance = hht->positive("newton_tolerance", s.newmark.newton_tolerance, "Newton tolerance");
    s.newmark.max_newton_iterations = hht->integer("max_newton_iterations", s.newmark.max_newton_iterations);
    read_jacobian_reuse(*hht, s.newmark);
    hht->reject_unknown_keys();
  }
  if (const auto ida = node.optional_child("ida")) s.ida = read_adaptive(*ida, true);
  if (const auto cvode = node.optional_child("cvode")) s.cvode = read_adaptive(*cvode, false);
  if (const auto esdirk = node.optional_child("esdirk")) s.esdirk = read_esdirk(*esdirk);
  if (const auto motion = node.optional_child("prescribed_motion")) s.prescribed = read_prescribed(*motion);
  if (const auto output = node.optional_child("output")) {
    s.line_nodes_every = output->integer("line_nodes_every", 0);
    if (s.line_nodes_every < 0) output->fail("line_nodes_every", "expected 0 (never) or a positive count of outputs");
    s.line_tensions = output->boolean("line_tensions", false);
    s.force_components = output->boolean("force_components", false);
    s.power = output->boolean("power", false);
    output->reject_unknown_keys();
  }
  if (const auto init = node.optional_child("initial")) {
    s.start_from_equilibrium = init->boolean("from_equilibrium", true);
    if (init->has("offset")) s.initial_offset = pose(*init, "offset");
    if (init->has("velocity")) s.initial_velocity = pose(*init, "velocity");
    init->reject_unknown_keys();
  }
  node.reject_unknown_keys();
  return s;
}

// A structure needs the platform it is clamped to, and its power budget is not written yet.
void check_structure_settings(const ModelDescription& model) {
  if (!model.structure.enabled) return;
  if (model.simulation.prescribed.type != "none")
    throw InputError(model.source_of("simulation.prescribed_motion"), "simulation.prescribed_motion",
                     "expected no prescribed motion with a structure (it is clamped to the platform, which a "
                     "prescribed motion does not model)");
  if (model.simulation.power)
    throw InputError(model.source_of("simulation.output.power"), "simulation.output.power",
                     "expected false with a structure: its power budget is not written yet");
}

}  // namespace

Matrix3 inertia_tensor_of(const InputNode& node) { return inertia_tensor(node); }

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

Matrix6 matrix6_of(const InputNode& node, const std::string& key) { return matrix6(node, key); }

ModelDescription read_model(YamlReader& reader) {
  const InputNode root = reader.root();
  ModelDescription model;
  model.file = reader.file();
  model.origins = reader.origins();
  model.name = root.text("name", "");
  model.environment = read_environment(root.child("environment"));

  if (const auto hydro = root.optional_child("hydro")) {
    model.hydro.axial_froude_krylov = hydro->boolean("axial_froude_krylov", true);
    if (const auto radiation = hydro->optional_child("radiation_damping"))
      model.hydro.radiation = read_radiation(*radiation, model.environment.rho);
    if (const auto rayleigh = hydro->optional_child("rayleigh_damping")) model.hydro.rayleigh = read_rayleigh(*rayleigh);
    hydro->reject_unknown_keys();
  }
  const InputNode platform = root.child("platform");
  read_rigid_masses(platform, "rigid_masses", model.masses);
  std::optional<BallastTrim> trim;
  if (platform.has("windio_file")) {
    trim = read_windio_platform(platform, model);
  } else if (platform.has("raft_file")) {
    read_raft_platform(platform, model);
  } else {
    if (model.masses.empty()) platform.fail("rigid_masses", "expected at least one rigid mass (the platform)");
    for (const InputNode& member : platform.sequence("members")) {
      std::vector<Member> copies = read_member(member, model.hydro.axial_froude_krylov);
      model.members.insert(model.members.end(), copies.begin(), copies.end());
    }
  }
  if (const auto potential = platform.optional_child("potential_flow")) {
    model.potential_flow = read_potential_flow(*potential, model.environment.rho, model.environment.g);
    if (model.potential_flow.all_members)
      for (Member& m : model.members) m.potential_flow = true;
  }
  if (const auto linear = platform.optional_child("linear")) {
    model.linear_damping = matrix6(*linear, "damping");
    model.linear_stiffness = matrix6(*linear, "stiffness");
    linear->reject_unknown_keys();
  }
  // Without members something else must float the platform: a linear heave stiffness, WAMIT's hydrostatics, or a
  // structure's hydrodynamic elements (a platform formed by beams), which are read below.
  const bool floated_otherwise = model.linear_stiffness(2, 2) > 0.0 ||
                                 (model.potential_flow.enabled && model.potential_flow.hydrostatics == "wamit");
  platform.reject_unknown_keys();
  const std::size_t turbine_masses_from = model.masses.size();
  if (const auto turbine = root.optional_child("turbine")) {
    read_rigid_masses(*turbine, "rigid_masses", model.masses);
    turbine->reject_unknown_keys();
  }
  if (const auto mooring = root.optional_child("mooring")) model.mooring = read_mooring(*mooring, model);
  if (trim) trim_variable_ballast(*trim, turbine_masses_from, model);
  if (const auto structure = root.optional_child("structure")) model.structure = read_structure(*structure);
  const bool structure_floats =
      std::any_of(model.structure.elements.begin(), model.structure.elements.end(),
                  [](const StructureElementDescription& e) { return e.submerged; });
  if (model.members.empty() && !floated_otherwise && !structure_floats)
    platform.fail("members", "expected at least one member: without members nothing floats the platform (no "
                             "buoyancy and no heave restoring; platform.linear.stiffness, or a structure's "
                             "elements with Cd or Ca, could give them)");
  model.simulation = read_simulation(root.child("simulation"));
  check_structure_settings(model);
  if (model.simulation.prescribed.type != "none" && model.mooring.lines.empty())
    throw InputError(model.source_of("mooring.lines"), "mooring.lines",
                     "expected at least one line (a prescribed motion drives the lines)");
  for (size_t j = 0; j < model.mooring.line_types.size(); ++j) {
    if (model.mooring.line_types[j].bending_stiffness == 0.0) continue;
    const std::string path = "mooring.line_types[" + std::to_string(j) + "].EI";
    if (model.simulation.power)
      throw InputError(model.source_of("simulation.output.power"), "simulation.output.power",
                       "expected false with a beam line type (EI > 0, " + path +
                           "): the power budget of beam lines is not written yet");
    if (model.mooring.seabed.contact == "constraint")
      throw InputError(model.source_of(path), path,
                       "expected mooring.seabed.contact: penalty with a beam line type (EI > 0), got constraint");
    if (model.mooring.seabed.friction_model == "stick_slip")
      throw InputError(model.source_of(path), path,
                       "expected EI = 0 with mooring.seabed.friction.model: stick_slip (beam lines have only the "
                       "regularised friction)");
  }
  if (model.mooring.seabed.contact == "constraint" && model.simulation.integrator != "ida")
    throw InputError(model.source_of("mooring.seabed.contact"), "mooring.seabed.contact",
                     "expected simulation.integrator: ida with contact: constraint (its algebraic rows need a DAE "
                     "integrator), got " + model.simulation.integrator + " (simulation.integrator from " +
                         model.source_of("simulation.integrator") + ")");
  if (model.simulation.prescribed.type != "none" && model.simulation.force_components)
    throw InputError(model.source_of("simulation.output.force_components"), "simulation.output.force_components",
                     "expected false with a prescribed motion (no platform is modelled, so it has no forces)");
  if (model.simulation.prescribed.type != "none" && model.simulation.power)
    throw InputError(model.source_of("simulation.output.power"), "simulation.output.power",
                     "expected false with a prescribed motion (no platform is modelled; the lines' power needs it)");
  if (model.simulation.prescribed.type == "table" && model.simulation.prescribed.times.back() < model.simulation.duration)
    throw InputError(model.source_of("simulation.prescribed_motion.file"),
                     "simulation.prescribed_motion.file", "expected the motion table to cover simulation.duration");
  root.reject_unknown_keys();
  reader.reject_unknown_keys();
  return model;
}

ModelDescription read_model_file(const std::string& path, const std::vector<std::string>& overrides) {
  YamlReader reader = YamlReader::from_file(path);
  for (const std::string& assignment : overrides) reader.set(assignment);
  return read_model(reader);
}

}  // namespace floatdyn
