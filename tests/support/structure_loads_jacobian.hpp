// Shared by the structure's hydrodynamic-load tests: the elements' coefficients, and the Jacobian of the loads
// (models/structure/structure_hydrodynamics.hpp) against central differences at a deformed moving state, for the
// submerged and the surface-piercing elements alike.
#pragma once

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "models/structure/structure_hydrodynamics.hpp"

namespace floatdyn::testing {

// The Morison coefficients of a structure element: diameter D (m), normal Ca, Cd and axial CaAx, CdAx.
inline LineType element_coefficients(double D, double Ca, double Cd, double CaAx, double CdAx) {
  LineType c;
  c.diameter = D;
  c.added_mass_normal = Ca;
  c.added_mass_tangential = CaAx;
  c.drag_normal = Cd;
  c.drag_tangential = CdAx;
  return c;
}

// The reference coordinates moved by 0.05 sin(1.3 i), velocities 0.4 cos(0.7 i), accelerations 0.2 sin(0.4 i + 1).
struct MovingState {
  Eigen::VectorXd q, v, a;
};
inline MovingState moving_state(const BeamStructure& s) {
  const Eigen::Index n = s.coordinates();
  MovingState m{s.reference_coordinates(), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    m.q[i] += 0.05 * std::sin(1.3 * static_cast<double>(i));
    m.v[i] = 0.4 * std::cos(0.7 * static_cast<double>(i));
    m.a[i] = 0.2 * std::sin(0.4 * static_cast<double>(i) + 1.0);
  }
  return m;
}

// dR/dq, dR/dv, dR/da of the loads' rows (R = -F) against central differences (step 1e-6), within 1e-6 of the
// largest entry.
inline void expect_hydrodynamic_jacobian_matches(const StructureHydrodynamics& h, const BeamStructure& s,
                                                 const SeaState& sea, double t, const MovingState& m,
                                                 const std::string& what) {
  const Eigen::Index n = s.coordinates();
  const auto rows = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    h.add_residual(s, sea, t, qq, vv, aa, r);
    return r;
  };
  for (int kind = 0; kind < 3; ++kind) {
    const Eigen::MatrixXd J(h.jacobian(s, sea, t, m.q, m.v, m.a, kind == 0, kind == 1, kind == 2));
    Eigen::MatrixXd fd(n, n);
    const double step = 1e-6;
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::VectorXd plus[3] = {m.q, m.v, m.a}, minus[3] = {m.q, m.v, m.a};
      plus[kind][j] += step;
      minus[kind][j] -= step;
      fd.col(j) = (rows(plus[0], plus[1], plus[2]) - rows(minus[0], minus[1], minus[2])) / (2.0 * step);
    }
    const double scale = fd.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 1.0) << what;
    EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6 * scale) << "d/d" << "qva"[kind] << ", " << what;
  }
}

}  // namespace floatdyn::testing
