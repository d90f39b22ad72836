// Beam fixtures for the model tests: a straight beam of N elements along x, a static Newton solve with
// fixed coordinates and load steps (re-basing the rotations after each step), and the linearised modes
// K phi = w^2 M phi on the free coordinates.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseLU>

#include "models/structure/beam_structure.hpp"

namespace floatdyn::testing {

// A slender beam: EI = 1e6 N m^2 about both axes (or EI_z = ratio EI_y), EA = GA = 1e10 N, GJ = 8e5 N m^2,
// m = 10 kg/m, rotary inertia m I / A = m EI / EA. Shear flexibility and rotary inertia change the
// Euler-Bernoulli values of a 10 m beam by ~1e-6 relative.
inline BeamSection slender_section(double bending_ratio_z = 1.0) {
  BeamSection s;
  s.axial_stiffness = 1e10;
  s.shear_stiffness_y = s.shear_stiffness_z = 1e10;
  s.torsional_stiffness = 8e5;
  s.bending_stiffness_y = 1e6;
  s.bending_stiffness_z = 1e6 * bending_ratio_z;
  s.mass_per_length = 10.0;
  s.inertia_y_per_length = s.mass_per_length * s.bending_stiffness_y / s.axial_stiffness;
  s.inertia_z_per_length = s.mass_per_length * s.bending_stiffness_z / s.axial_stiffness;
  s.polar_inertia_per_length = s.inertia_y_per_length + s.inertia_z_per_length;
  return s;
}

// N equal elements from (0, 0, 0) to (L, 0, 0), section axis 2 along world y.
inline BeamStructure straight_beam(int elements, double length, const BeamSection& section,
                                   BeamMassModel mass = BeamMassModel::consistent,
                                   RayleighCoefficients damping = {0.0, 0.0}) {
  std::vector<BeamNode> nodes(static_cast<size_t>(elements + 1));
  std::vector<BeamElementSpec> specs;
  for (int i = 0; i <= elements; ++i) nodes[static_cast<size_t>(i)].position = Vector3(length * i / elements, 0.0, 0.0);
  for (int e = 0; e < elements; ++e) {
    BeamElementSpec s;
    s.node_a = e;
    s.node_b = e + 1;
    s.section = section;
    s.damping = damping;
    specs.push_back(s);
  }
  return BeamStructure(std::move(nodes), specs, mass);
}

// Fixed coordinates: all six of node 0 (a clamp).
inline std::vector<bool> clamped_at_node_0(const BeamStructure& beam) {
  std::vector<bool> fixed(static_cast<size_t>(beam.coordinates()), false);
  for (int j = 0; j < 6; ++j) fixed[static_cast<size_t>(j)] = true;
  return fixed;
}

inline std::vector<int> free_indices(const std::vector<bool>& fixed) {
  std::vector<int> free;
  for (size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i]) free.push_back(static_cast<int>(i));
  return free;
}

// Static equilibrium R(q, 0, 0) = 0 on the free coordinates, the loads raised to their full value in
// `steps` equal load steps, Newton to |dq| < 1e-12 (1 + |q|) at each, the rotations re-based after each.
inline Eigen::VectorXd solve_statics(BeamStructure& beam, Eigen::VectorXd q, const std::vector<bool>& fixed,
                                     int steps = 1) {
  const std::vector<int> free = free_indices(fixed);
  std::vector<int> position(fixed.size(), -1);
  for (size_t k = 0; k < free.size(); ++k) position[static_cast<size_t>(free[k])] = static_cast<int>(k);
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
  Eigen::VectorXd r;
  for (int step = 1; step <= steps; ++step) {
    beam.set_load_factor(static_cast<double>(step) / steps);
    bool converged = false;
    for (int iteration = 0; iteration < 40 && !converged; ++iteration) {
      beam.residual(q, zero, zero, r);
      const Eigen::SparseMatrix<double> J = beam.jacobian(q, zero, zero, 1.0, 0.0, 0.0);
      std::vector<Eigen::Triplet<double>> reduced;
      for (int col = 0; col < J.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(J, col); it; ++it) {
          const int i = position[static_cast<size_t>(it.row())], j = position[static_cast<size_t>(it.col())];
          if (i >= 0 && j >= 0) reduced.emplace_back(i, j, it.value());
        }
      Eigen::SparseMatrix<double> K(n, n);
      K.setFromTriplets(reduced.begin(), reduced.end());
      Eigen::VectorXd rhs(n);
      for (Eigen::Index k = 0; k < n; ++k) rhs[k] = r[free[static_cast<size_t>(k)]];
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
      if (lu.info() != Eigen::Success) throw std::runtime_error("solve_statics: singular stiffness");
      const Eigen::VectorXd dq = lu.solve(rhs);
      double largest = 0.0;
      for (Eigen::Index k = 0; k < n; ++k) {
        const int i = free[static_cast<size_t>(k)];
        q[i] -= dq[k];
        largest = std::max(largest, std::abs(dq[k]) / (1.0 + std::abs(q[i])));
      }
      converged = largest < 1e-12;
    }
    if (!converged) throw std::runtime_error("solve_statics: Newton did not converge");
    beam.rebase_rotations(q, zero);
  }
  return q;
}

// A dense matrix restricted to the free coordinates.
inline Eigen::MatrixXd restricted(const Eigen::SparseMatrix<double>& A, const std::vector<int>& free) {
  const Eigen::MatrixXd dense(A);
  Eigen::MatrixXd out(free.size(), free.size());
  for (size_t i = 0; i < free.size(); ++i)
    for (size_t j = 0; j < free.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = dense(free[i], free[j]);
  return out;
}

struct BeamModes {
  Eigen::VectorXd frequencies;  // rad/s, ascending
  Eigen::MatrixXd shapes;       // columns on the free coordinates, M-normalised
};

// Linearised modes about q (at rest): K = dR/dq, M = dR/da, both symmetrised.
inline BeamModes beam_modes(const BeamStructure& beam, const Eigen::VectorXd& q, const std::vector<int>& free) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(beam.coordinates());
  Eigen::MatrixXd K = restricted(beam.jacobian(q, zero, zero, 1.0, 0.0, 0.0), free);
  Eigen::MatrixXd M = restricted(beam.jacobian(q, zero, zero, 0.0, 0.0, 1.0), free);
  K = 0.5 * (K + K.transpose()).eval();
  M = 0.5 * (M + M.transpose()).eval();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M);
  if (solver.info() != Eigen::Success) throw std::runtime_error("beam_modes: eigen solver failed");
  BeamModes modes;
  modes.frequencies = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  modes.shapes = solver.eigenvectors();
  return modes;
}

}  // namespace floatdyn::testing
