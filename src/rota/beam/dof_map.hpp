#pragma once
// The blade's degrees of freedom: every node's dofs (the "full" vector) and the free ones left
// by the root constraints, with full = P free (P sparse: each full dof is a combination of at
// most a few free ones, e.g. the exact clamp v' = gamma at the root).
#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "rota/beam/frames.hpp"

namespace rota::beam {

// Degrees of freedom of an end node, in the element frame (u axial, v lag, w flap, phi twist):
// [u, u', v, v', w, w', phi, gamma_eta, gamma_zeta, alpha]; element-internal (mid) node:
// [phi, gamma_eta, gamma_zeta, alpha]. The axial slope u' is a nodal dof (u is a Hermite cubic
// like v and w) so that the tangent (1 + u', v', w'), and with it the section rotation, is
// continuous between elements (docs/theory-beam.md, "Axial interpolation").
enum NodeDof { kU = 0, kUx, kV, kVx, kW, kWx, kPhi, kGe, kGz, kAlpha, kNodeDofs };
enum MidDof { kMidPhi = 0, kMidGe, kMidGz, kMidAlpha, kMidDofs };
constexpr int kElementDofs = 2 * int(kNodeDofs) + int(kMidDofs);  // 24

enum class DofField { axial, lag, flap, torsion, shear, warping };

// A linear spring and damper on one free dof (a root hinge).
struct RootSpring {
  int dof = 0;
  double stiffness = 0.0, damping = 0.0;
};

struct DofMap {
  int full_count = 0;
  int free_count = 0;
  std::vector<std::vector<std::pair<int, double>>> to_free;  // per full dof: (free dof, coefficient)
  std::vector<DofField> field;                               // per free dof
  std::vector<DofField> full_field;                          // per full dof
  std::vector<bool> in_tip;                                  // per free dof: of a node of a turned (swept or drooped) tip
  std::vector<RootSpring> springs;
  Vec3<double> omega_blade{};  // rotor angular velocity in blade-frame components

  Eigen::VectorXd expand(const Eigen::VectorXd& q) const;        // P q
  Eigen::VectorXd reduce(const Eigen::VectorXd& r) const;        // P^T r
  Eigen::MatrixXd reduce(const Eigen::MatrixXd& K) const;        // P^T K P
};

}  // namespace rota::beam
