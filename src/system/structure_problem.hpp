// A beam structure (models/structure/beam_structure.hpp) on its own as one SecondOrderProblem (issue 13):
// the unknowns are the node coordinates that are not fixed; a fixed coordinate is held at its reference
// value (a clamp fixes all six of a node, a pin its three positions).
//
// Coordinates "node<i>.x", ".y", ".z" (m) and "node<i>.rx", ".ry", ".rz" (rad, the rotation vector on top
// of the node's reference rotation). A node's three rotation coordinates are all fixed or all free, so that
// re-basing (BeamStructure::rebase_rotations) never moves a held rotation. A driver calls rebase_if_beyond
// between steps and re-initialises the integrator when it returns true: the rotation vectors then stay far
// from the tangent's singularity at 2 pi, whatever the rotation (the integrators know nothing of it).
//
// The pattern is the structure's: every pair of free coordinates of the nodes of one element or spring, and
// each node's own 6 x 6 block.
#pragma once

#include <string>
#include <vector>

#include "integrators/problem.hpp"
#include "models/structure/beam_structure.hpp"

namespace floatdyn {

class StructureProblem final : public SecondOrderProblem {
 public:
  // fixed: one flag per structure coordinate (6 per node). std::invalid_argument for a wrong size, a node
  // with some but not all of its rotation coordinates fixed, or nothing free.
  StructureProblem(BeamStructure structure, std::vector<bool> fixed);

  int size() const override { return static_cast<int>(free_.size()); }
  const SparsePattern& pattern() const override { return pattern_; }
  Status residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  Eigen::VectorXd& r) override;
  Status jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                  double c_q, double c_v, double c_a, SparseMatrix& J) override;
  std::string coordinate_name(int i) const override;
  std::string last_error() const override { return last_error_; }

  const BeamStructure& structure() const { return structure_; }
  // The free coordinates of the reference state.
  Eigen::VectorXd initial_coordinates() const;
  // The structure's full coordinates (6 per node) from free coordinates; velocities zero where fixed.
  Eigen::VectorXd full_coordinates(const Eigen::VectorXd& q) const;
  Eigen::VectorXd full_velocities(const Eigen::VectorXd& v) const;
  BeamEnergy energy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  // If some node's |psi| exceeds limit (rad), re-bases every node's rotation (q, v of the free coordinates
  // updated, the motion unchanged) and returns true: the caller must re-initialise its integrator.
  bool rebase_if_beyond(double limit, Eigen::VectorXd& q, Eigen::VectorXd& v);

 private:
  BeamStructure structure_;
  std::vector<bool> fixed_;
  std::vector<int> free_;      // structure coordinate of each unknown
  std::vector<int> position_;  // unknown of each structure coordinate, -1 if fixed
  Eigen::VectorXd held_;       // full coordinates with the fixed values
  SparsePattern pattern_;
  std::string last_error_;
};

}  // namespace floatdyn
