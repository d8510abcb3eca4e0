#pragma once
// Interpolation inside one beam element: Hermite cubics for axial u, lag v and flap w,
// quadratic Lagrange (end nodes + mid node) for twist phi, the two shears and warping.
#include <Eigen/Dense>

#include "rota/beam/beam_kinematics.hpp"
#include "rota/beam/blade_model.hpp"

namespace rota::beam {

using ShapeMatrix = Eigen::Matrix<double, kLocals, kElementDofs>;

// Local element dof index of a field at an end node (0: inboard, 1: outboard) or at the mid node.
constexpr int end_dof(int node, int dof) { return node == 0 ? dof : int(kNodeDofs) + int(kMidDofs) + dof; }
constexpr int mid_dof(int dof) { return kNodeDofs + dof; }

// The 17 local kinematic variables at xi in [0, 1] of an element of length l: k = N q_e.
ShapeMatrix shape_matrix(double xi, double l);

}  // namespace rota::beam
