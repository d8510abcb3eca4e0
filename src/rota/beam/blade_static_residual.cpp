// BladeModel::static_residual: the residual at rest (q_dot = q_ddot = 0) through the elements'
// fast point forces at rest; the same sum as BladeModel::residual(q) to round-off.
#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/core/dual.hpp"

namespace rota::beam {

Eigen::VectorXd BladeModel::static_residual(const Eigen::VectorXd& q) const {
  using Dual9 = Dual<double, kNodeDofs>;
  const Eigen::VectorXd Q = dofs_.expand(q);
  Eigen::VectorXd Rfull = Eigen::VectorXd::Zero(dofs_.full_count);
  const AirContext air = air_context(true);
  const Vec3<double> om0 = scaled_omega(dofs_.omega_blade);
  for (const Element& e : elements_) {
    ElementVector qe;
    for (int i = 0; i < kElementDofs; ++i) qe(i) = Q(e.full[i]);
    Eigen::Matrix<double, kNodeDofs, kNodeDofs> J;
    if (e.junction) {  // the tip element's inboard dofs through the junction map, and its Jacobian
      std::array<Dual9, kNodeDofs> in;
      for (int i = 0; i < kNodeDofs; ++i) in[i] = Dual9::variable(qe(i), i);
      const std::array<Dual9, kNodeDofs> out = junction_map(in, e.junction_geometry);
      for (int i = 0; i < kNodeDofs; ++i) {
        qe(i) = out[i].v;
        for (int j = 0; j < kNodeDofs; ++j) J(i, j) = out[i].d[j];
      }
    }
    ElementVector r = e.static_residual(qe, mul(e.frame, om0), load_factor_, air);
    if (e.junction) r.head<kNodeDofs>() = J.transpose() * r.head<kNodeDofs>();
    for (int i = 0; i < kElementDofs; ++i) Rfull(e.full[i]) += r(i);
  }
  Eigen::VectorXd R = dofs_.reduce(Rfull);
  for (const RootSpring& sp : dofs_.springs) R(sp.dof) += sp.stiffness * q(sp.dof);
  return R;
}

Eigen::Vector3d BladeModel::airload_force(const Eigen::VectorXd& q) const {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  const AirContext air = air_context(true);
  if (!air.aero) return out;
  const Eigen::VectorXd Q = dofs_.expand(q);
  Locals<double> rest;
  rest.fill(0.0);
  const Vec3<double> om0 = scaled_omega(dofs_.omega_blade);
  for (const Element& e : elements_) {
    ElementVector qe;
    for (int i = 0; i < kElementDofs; ++i) qe(i) = Q(e.full[i]);
    if (e.junction) {
      std::array<double, kNodeDofs> in;
      for (int i = 0; i < kNodeDofs; ++i) in[i] = qe(i);
      const std::array<double, kNodeDofs> out_j = junction_map(in, e.junction_geometry);
      for (int i = 0; i < kNodeDofs; ++i) qe(i) = out_j[i];
    }
    const Vec3<double> om = mul(e.frame, om0);
    const Mat3<double> to_rot = transpose(e.from_rotating);
    for (size_t g = 0; g < e.points.size(); ++g) {
      PointData p = e.points[g];
      p.omega = om;
      const Eigen::Matrix<double, kLocals, 1> kv = e.shapes[g] * qe;
      Locals<double> k;
      for (int i = 0; i < kLocals; ++i) k[i] = kv(i);
      const PointAirloads<double> r = point_airloads(k, rest, rest, p, e.air_at(p, air), *air.aero);
      const Vec3<double> Fr = mul(to_rot, Vec3<double>{r.force[0], r.force[1], r.force[2]});
      for (int c = 0; c < 3; ++c) out(c) += e.weights[g] * Fr[c];
    }
  }
  return out;
}

}  // namespace rota::beam
