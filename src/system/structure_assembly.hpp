// A flexible structure (models/structure/beam_structure.hpp, issue 13) clamped at one node to the platform, placed
// in the coupled system's coordinates: the free nodes' six coordinates each from `first_coordinate` on; the clamped
// node has none of its own, its motion is the body's (elimination).
//
// Clamp (clamp_kinematics.hpp), body point p (the node's position at rest, body frame), the node's frame at rest the
// identity: exp(psi_c) = R(theta), the node frame turns with the body. The clamped node's residual rows r_c = [F; m]
// (its d'Alembert force and the elements' internal forces on it, the force the body must supply; m = T^T M) act on
// the platform by virtual work: body rows += Phi^T r_c.
// Jacobian, exact: the clamp's coordinates as dual functions of the body's (seeded with c_q, c_v, c_a), composed
// with the structure's partials in them (BeamStructure::node_jacobian, once each for dR/dq, dR/dv, dR/da: exact in
// the clamped node's rows and columns); the body rows x free columns Phi^T (the clamped rows of the structure's J).
//
// Submerged elements carry hydrodynamic loads and buoyancy (models/structure/structure_hydrodynamics.hpp) from the
// sea given at construction, at the time t of each evaluation; they enter the structure's residual and Jacobian
// before the clamp's elimination, so they reach the platform's rows as every other structural load does.
//
// Not re-based: the structure's rotation vectors (relative to the reference frames) must stay well below pi (a tower
// on a floating platform turns by degrees).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "integrators/problem.hpp"
#include "models/structure/beam_structure.hpp"
#include "models/structure/body_motion.hpp"
#include "models/structure/structure_hydrodynamics.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

struct ClampedStructure {
  BeamStructure structure;
  int clamp_node = 0;
  std::vector<std::string> node_names;  // one per structure node, for coordinate names and outputs
  StructureHydrodynamics hydrodynamics;  // the submerged elements' loads (none: a structure in the air)
};

class StructureAssembly {
 public:
  StructureAssembly() = default;
  // sea: the water of the submerged elements' loads; may be null only when the structure has none (else
  // std::invalid_argument).
  StructureAssembly(ClampedStructure structure, int first_coordinate, std::shared_ptr<const SeaState> sea = nullptr);

  bool present() const { return spec_.has_value(); }
  int size() const { return size_; }
  int offset() const { return first_; }
  const BeamStructure& structure() const { return spec_->structure; }
  const StructureHydrodynamics& hydrodynamics() const { return spec_->hydrodynamics; }
  int clamp_node() const { return spec_->clamp_node; }
  const std::string& node_name(int i) const { return spec_->node_names[static_cast<size_t>(i)]; }
  // First global coordinate of node i, -1 for the clamped node.
  int node_coordinate(int i) const { return coordinate_[static_cast<size_t>(i)]; }
  // The body point of the clamp (m, body frame).
  const Vector3& clamp_point() const { return clamp_point_; }
  // Global coordinates whose rows or columns couple to the body (the free nodes sharing an element with the clamp).
  const std::vector<Index>& coupled_coordinates() const { return coupled_; }
  // All free coordinates of the structure (global), in order.
  std::vector<Index> coordinates() const;
  bool is_rotation(int global) const;
  // "structure.<node>.x" ... "structure.<node>.psi_z", or empty when global is not a structure coordinate.
  std::string coordinate_name(int global) const;
  void add_pattern_entries(std::vector<std::pair<Index, Index>>& entries) const;

  // The structure's coordinates (6 per node) with the clamped node's from the body's (the first six of q, v, a).
  void structure_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Eigen::VectorXd& qs, Eigen::VectorXd& vs, Eigen::VectorXd& as) const;
  // Writes the free nodes' rows into r and returns Phi^T r_c, the structure's load on the body rows.
  Vector6 residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                   Eigen::VectorXd& r) const;
  // Adds the structure's entries of J (free x free, free x body, body x free) and returns the body rows' part as
  // a dual in the body directions qd, vd, ad (seeded with c_q, c_v, c_a by the caller).
  Vec6<BodyDual> jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, double c_q,
                          double c_v, double c_a, const Vec6<BodyDual>& qd, const Vec6<BodyDual>& vd,
                          const Vec6<BodyDual>& ad, SparseMatrix& J) const;
  // The force and moment (world; the moment about the clamp point) the body exerts on the clamped node: r_c as a
  // wrench, [F; T^-T m] (N, N m).
  Vector6 clamp_load(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) const;
  // The free nodes moved rigidly with the body at q_body (undeformed), into q.
  void place_rigidly(const Vector6& q_body, Eigen::VectorXd& q) const;

 private:
  std::optional<ClampedStructure> spec_;
  std::shared_ptr<const SeaState> sea_;
  int first_ = 0;
  int size_ = 0;
  Vector3 clamp_point_ = Vector3::Zero();
  std::vector<int> coordinate_;  // per node
  std::vector<Index> coupled_;

  // The node pairs (a, b) that an element or a two-node spring joins (a ground spring joins none).
  std::vector<std::pair<int, int>> joined_pairs() const;
  // The structure's residual in its own coordinates (rs, 6 a node), the submerged elements' loads included.
  void structure_residual(double t, const Eigen::VectorXd& qs, const Eigen::VectorXd& vs, const Eigen::VectorXd& as,
                          Eigen::VectorXd& rs) const;
};

}  // namespace floatdyn
