#pragma once
// Fast exact tangents of the point forces at rest (q_dot = q_ddot = 0), by the chain rule over
// the two kinematic maps that carry all the nonlinearity: the section strains (8 nonlinear
// variables) and the deformed triad of the section position basis (4 variables). Their gradients
// and Hessians come from one pass of second-order forward automatic differentiation on those
// small maps only (value, gradient and packed symmetric Hessian together); the result equals the
// automatic derivative of point_forces (tested), at a fraction of its cost (about 6 us a point).
#include <Eigen/Dense>

#include "rota/beam/beam_point.hpp"

namespace rota::beam {

using LocalVector = Eigen::Matrix<double, kLocals, 1>;
using LocalMatrix = Eigen::Matrix<double, kLocals, kLocals>;

struct PointTangents {
  LocalVector f;            // point forces at rest
  LocalMatrix K, C, M;      // df/dk, df/dk_dot, df/dk_ddot
};

PointTangents point_tangents(const Locals<double>& k, const PointData& p, bool need_damping_and_mass);

// The point forces at rest alone (= point_forces(k, 0, 0, p) = point_tangents(k, p, .).f, to
// round-off), by the same chain rule on first-order numbers: 1.2 us against 2.1 us for
// point_forces<double>, which differentiates the whole integrand. For the static residual (the
// element's residual at q_dot = q_ddot = 0); not yet called by the element.
LocalVector point_forces_at_rest(const Locals<double>& k, const PointData& p);

}  // namespace rota::beam
