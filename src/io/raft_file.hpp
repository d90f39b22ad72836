// Reads the platform of a RAFT design file (YAML, github.com/WISDEM/RAFT, designs/*.yaml) into floatdyn members and
// rigid masses: each member's outer shape and hydrodynamic coefficients become a floatdyn member (repeated over its
// headings), and its shell, end caps and bulkheads, and ballast become one rigid mass per copy, with the mass, centre
// of gravity and inertia of those solids (models/structure/frustum_mass.hpp). Only `platform` is read; the file's
// other sections (turbine, mooring, site, cases, settings) are left alone.
//
// Sample use:
//   const RaftPlatform p = read_raft_file("OC4semi.yaml");
//   model.members.insert(model.members.end(), p.members.begin(), p.members.end());
//
// Member keys, with RAFT's defaults: name, rA, rB, shape (circ only), stations, d, t (0), rho_shell (8500),
// l_fill (0, in the stations' units, per section from its first station), rho_fill (1025, per section),
// cap_stations, cap_t, cap_d_in (caps and bulkheads inside the shell: at the first or last station they extend into
// the member, two at one station are the caps of the sections below and above it, any other is centred on its
// station), Cd (0.6), Ca (0.97), CdEnd (0.6), CaEnd (0.6) (one number or one per station), dlsMax (the platform's,
// else 5), heading (deg). Ignored: type, gamma, potMod (floatdyn uses strip theory for every member: a note), E, G.
// Refused: rectangular shapes, non-zero Cd_q, Ca_q, extensionA, extensionB, MCF true. Platform keys: members,
// dlsMax; the potential-flow settings (potModMaster, min_freq_BEM, dz_BEM, da_BEM, hydroPath, potFirstOrder,
// potSecOrder, ...) are ignored with a note; yaw_stiffness and additional_effects are refused. Members that lie
// entirely above the still water level give only their mass (floatdyn's members carry hydrodynamic loads).
#pragma once

#include <string>
#include <vector>

#include "models/hydro/member.hpp"
#include "models/structure/mass_properties.hpp"

namespace floatdyn {

struct RaftPlatform {
  std::vector<Member> members;    // wetted members, repeated over their headings ("name_1", "name_2", ...)
  std::vector<RigidMass> masses;  // shell, caps and ballast of every member copy, body frame
  std::vector<std::string> notes; // what floatdyn ignores, one line each "<file>: ..."
  double shell_mass = 0.0;        // kg, shells, caps and bulkheads
  double ballast_mass = 0.0;      // kg
};

// InputError naming the file and the key path (platform.members[2].t) for anything it cannot take.
RaftPlatform read_raft_file(const std::string& path);

}  // namespace floatdyn
