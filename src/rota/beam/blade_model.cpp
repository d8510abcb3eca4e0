#include "rota/beam/blade_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_mesh.hpp"
#include "rota/core/dual.hpp"

namespace rota::beam {

double RotorInput::omega() const { return rpm * 2.0 * M_PI / 60.0; }

BladeModel::BladeModel(const StructuralCase& c) : case_(c) {
  omega_ = c.rotor.omega();
  pitch_.angle = c.rotor.collective_deg * M_PI / 180.0;
  build_mesh();
}
BladeModel::~BladeModel() = default;
BladeModel::BladeModel(const BladeModel&) = default;
BladeModel& BladeModel::operator=(const BladeModel&) = default;

void BladeModel::build_mesh() {
  BladeMesh mesh = build_blade_mesh(case_);
  elements_ = std::move(mesh.elements);
  dofs_ = std::move(mesh.dofs);
  n_free_ = dofs_.free_count;
  dof_field_ = dofs_.field;
}

int BladeModel::node_count() const { return int(elements_.size()) + 1; }

namespace {

using Dual9 = Dual<double, kNodeDofs>;
using Dual99 = Dual<Dual9, kNodeDofs>;

// The local dofs of an element (and rates) from the full vector, through the junction map.
struct LocalState {
  ElementVector q, qd, qdd;
  Eigen::Matrix<double, kNodeDofs, kNodeDofs> jacobian;  // d(local inboard)/d(junction dofs)
};

LocalState gather(const BladeModel::Element& e, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                  const Eigen::VectorXd& qdd) {
  LocalState s;
  for (int i = 0; i < kElementDofs; ++i) {
    s.q(i) = q(e.full[i]);
    s.qd(i) = qd(e.full[i]);
    s.qdd(i) = qdd(e.full[i]);
  }
  s.jacobian.setIdentity();
  if (!e.junction) return s;
  using J = Jet<Dual9>;
  std::array<J, kNodeDofs> in;
  for (int i = 0; i < kNodeDofs; ++i)
    in[i] = J::motion(Dual9::variable(s.q(i), i), Dual9(s.qd(i)), Dual9(s.qdd(i)));
  const std::array<J, kNodeDofs> out = junction_map(in, e.junction_geometry);
  for (int i = 0; i < kNodeDofs; ++i) {
    s.q(i) = out[i].c0.v;
    s.qd(i) = out[i].rate().v;
    s.qdd(i) = out[i].acceleration().v;
    for (int j = 0; j < kNodeDofs; ++j) s.jacobian(i, j) = out[i].c0.d[j];
  }
  return s;
}

}  // namespace

Eigen::VectorXd BladeModel::residual(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) const {
  const Eigen::VectorXd Q = dofs_.expand(q), Qd = dofs_.expand(qd), Qdd = dofs_.expand(qdd);
  Eigen::VectorXd Rfull = Eigen::VectorXd::Zero(dofs_.full_count);
  const Vec3<double> om0 = dofs_.omega_blade;
  const AirContext air = air_context(true);
  for (const Element& e : elements_) {
    const LocalState s = gather(e, Q, Qd, Qdd);
    const Vec3<double> om = mul(e.frame, scaled_omega(om0));
    ElementVector r = e.residual(s.q, s.qd, s.qdd, om, load_factor_, air);
    if (e.junction) r.head<kNodeDofs>() = s.jacobian.transpose() * r.head<kNodeDofs>();
    for (int i = 0; i < kElementDofs; ++i) Rfull(e.full[i]) += r(i);
  }
  Eigen::VectorXd R = dofs_.reduce(Rfull);
  for (const RootSpring& sp : dofs_.springs) R(sp.dof) += sp.stiffness * q(sp.dof) + sp.damping * qd(sp.dof);
  return R;
}

Eigen::VectorXd BladeModel::residual(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(q.size());
  return residual(q, z, z);
}

Vec3<double> BladeModel::scaled_omega(const Vec3<double>& om) const {
  const double s = std::sqrt(load_factor_);
  return {om[0] * s, om[1] * s, om[2] * s};
}

AirContext BladeModel::air_context(bool with_airloads) const {
  AirContext c;
  if (!with_airloads || !case_.aero.enabled) return c;
  c.aero = &case_.aero;
  c.inflow = inflow_;
  c.omega = omega_ * std::sqrt(load_factor_);
  c.radius = case_.rotor.radius;
  return c;
}

Tangents BladeModel::assemble(const Eigen::VectorXd& q, bool all, bool with_airloads) const {
  const Eigen::VectorXd Q = dofs_.expand(q);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(Q.size());
  const int nf = dofs_.full_count;
  const AirContext air = air_context(with_airloads);
  Tangents full;
  full.K = Eigen::MatrixXd::Zero(nf, nf);
  if (all) full.C = full.M = Eigen::MatrixXd::Zero(nf, nf);
  for (const Element& e : elements_) {
    const LocalState s = gather(e, Q, z, z);
    const Vec3<double> om = mul(e.frame, scaled_omega(dofs_.omega_blade));
    ElementTangents t = e.tangents(s.q, om, load_factor_, all, air);
    if (e.junction) {
      // K_in = L^T K L + sum_i r_i d2(local_i)/d(in)^2 ; C, M: L^T (.) L (at rest)
      Eigen::Matrix<double, kElementDofs, kElementDofs> L = Eigen::Matrix<double, kElementDofs, kElementDofs>::Identity();
      L.topLeftCorner<kNodeDofs, kNodeDofs>() = s.jacobian;
      std::array<Dual99, kNodeDofs> in;
      for (int i = 0; i < kNodeDofs; ++i) {
        Dual9 inner = Dual9::variable(Q(e.full[i]), i);
        Dual99 x(inner);
        x.d[i] = Dual9(1.0);
        in[i] = x;
      }
      const std::array<Dual99, kNodeDofs> out = junction_map(in, e.junction_geometry);
      Eigen::Matrix<double, kNodeDofs, kNodeDofs> H = Eigen::Matrix<double, kNodeDofs, kNodeDofs>::Zero();
      for (int i = 0; i < kNodeDofs; ++i)
        for (int a = 0; a < kNodeDofs; ++a)
          for (int b = 0; b < kNodeDofs; ++b) H(a, b) += t.r(i) * out[i].d[a].d[b];
      t.K = L.transpose() * t.K * L;
      t.K.topLeftCorner<kNodeDofs, kNodeDofs>() += H;
      if (all) {
        t.C = L.transpose() * t.C * L;
        t.M = L.transpose() * t.M * L;
      }
    }
    for (int i = 0; i < kElementDofs; ++i)
      for (int j = 0; j < kElementDofs; ++j) {
        full.K(e.full[i], e.full[j]) += t.K(i, j);
        if (all) {
          full.C(e.full[i], e.full[j]) += t.C(i, j);
          full.M(e.full[i], e.full[j]) += t.M(i, j);
        }
      }
  }
  Tangents red;
  red.K = dofs_.reduce(full.K);
  if (all) {
    red.C = dofs_.reduce(full.C);
    red.M = dofs_.reduce(full.M);
  }
  for (const RootSpring& sp : dofs_.springs) {
    red.K(sp.dof, sp.dof) += sp.stiffness;
    if (all) red.C(sp.dof, sp.dof) += sp.damping;
  }
  return red;
}

Tangents BladeModel::tangents(const Eigen::VectorXd& q, bool with_airloads) const {
  return assemble(q, true, with_airloads);
}
Eigen::MatrixXd BladeModel::stiffness(const Eigen::VectorXd& q) const { return assemble(q, false, true).K; }

double BladeModel::max_angle_of_attack(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const AirContext air = air_context(true);
  if (!air.aero) return 0.0;
  const Eigen::VectorXd Q = dofs_.expand(q), Qd = dofs_.expand(qd), z = Eigen::VectorXd::Zero(Q.size());
  double worst = 0.0;
  for (const Element& e : elements_) {
    const LocalState s = gather(e, Q, Qd, z);
    const Vec3<double> om = mul(e.frame, scaled_omega(dofs_.omega_blade));
    for (size_t g = 0; g < e.points.size(); ++g) {
      PointData p = e.points[g];
      p.omega = om;
      if (!(p.radius > kStallCheckRadius * case_.rotor.radius)) continue;
      const Eigen::Matrix<double, kLocals, 1> kv = e.shapes[g] * s.q, kdv = e.shapes[g] * s.qd;
      Locals<double> k, kd, kdd;
      for (int i = 0; i < kLocals; ++i) k[i] = kv(i), kd[i] = kdv(i), kdd[i] = 0.0;
      const PointAirloads<double> r = point_airloads(k, kd, kdd, p, e.air_at(p, air), *air.aero);
      // where the in-plane flow is slow (the edge of the reverse-flow circle) the angle tends to
      // 90 deg at a negligible dynamic pressure: watched from kStallCheckSpeed Omega R only
      if (!r.loads.reversed && r.flow.U_eta > kStallCheckSpeed * omega_ * case_.rotor.radius)
        worst = std::max(worst, std::abs(std::atan2(-r.flow.U_zeta, r.flow.U_eta)));
    }
  }
  return worst;
}

AirloadResultant BladeModel::airload_resultant(const Eigen::VectorXd& q, bool gradient) const {
  AirloadResultant out;
  const AirContext air = air_context(true);
  if (!air.aero) return out;
  using D = Dual<double, int(kAeroIdx.size())>;
  const Eigen::VectorXd Q = dofs_.expand(q);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(Q.size());
  Eigen::MatrixXd G_full;
  if (gradient) G_full = Eigen::MatrixXd::Zero(3, dofs_.full_count);
  const Locals<D> rest = [] { Locals<D> r; r.fill(D(0.0)); return r; }();
  for (const Element& e : elements_) {
    const LocalState s = gather(e, Q, z, z);
    const Vec3<double> om = mul(e.frame, scaled_omega(dofs_.omega_blade));
    const Mat3<double> to_rot = transpose(e.from_rotating);
    Eigen::Matrix<double, 3, kElementDofs> Ge = Eigen::Matrix<double, 3, kElementDofs>::Zero();
    for (size_t g = 0; g < e.points.size(); ++g) {
      PointData p = e.points[g];
      p.omega = om;
      const Eigen::Matrix<double, kLocals, 1> kv = e.shapes[g] * s.q;
      Locals<D> k;
      for (int i = 0; i < kLocals; ++i) k[i] = D(kv(i));
      for (int j = 0; j < int(kAeroIdx.size()); ++j) k[kAeroIdx[j]].d[j] = 1.0;
      const PointAirloads<D> r = point_airloads(k, rest, rest, p, e.air_at(p, air), *air.aero);
      const double w = e.weights[g];
      // outboard of 25 % R only: near the hub the inflow angle tends to 90 deg where a real blade
      // has its root cut-out, so the stall warning would always fire there
      if (!r.loads.reversed && p.radius > kStallCheckRadius * case_.rotor.radius)
        out.max_angle_of_attack =
            std::max(out.max_angle_of_attack, std::abs(std::atan2(-r.flow.U_zeta.v, r.flow.U_eta.v)));
      Vec3<double> F{r.force[0].v, r.force[1].v, r.force[2].v}, Mo{r.moment[0].v, r.moment[1].v, r.moment[2].v};
      const Vec3<double> pos{p.origin[0] + p.x + kv(kLu), p.origin[1] + kv(kLv), p.origin[2] + kv(kLw)};
      const Vec3<double> arm{pos[1] * F[2] - pos[2] * F[1], pos[2] * F[0] - pos[0] * F[2], pos[0] * F[1] - pos[1] * F[0]};
      const Vec3<double> Fr = mul(to_rot, F), Mr = mul(to_rot, Vec3<double>{Mo[0] + arm[0], Mo[1] + arm[1], Mo[2] + arm[2]});
      for (int c = 0; c < 3; ++c) {
        out.force(c) += w * Fr[c];
        out.moment(c) += w * Mr[c];
      }
      if (!gradient) continue;
      Eigen::Matrix<double, 3, kLocals> dF = Eigen::Matrix<double, 3, kLocals>::Zero();
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < int(kAeroIdx.size()); ++j)
          for (int i = 0; i < 3; ++i) dF(c, kAeroIdx[j]) += to_rot[c][i] * r.force[i].d[j];
      Ge.noalias() += w * dF * e.shapes[g];
    }
    if (!gradient) continue;
    if (e.junction) Ge.leftCols<kNodeDofs>() = Ge.leftCols<kNodeDofs>() * s.jacobian;
    for (int i = 0; i < kElementDofs; ++i) G_full.col(e.full[i]) += Ge.col(i);
  }
  if (gradient) {
    out.force_gradient.resize(3, dofs_.free_count);
    for (int c = 0; c < 3; ++c) out.force_gradient.row(c) = dofs_.reduce(Eigen::VectorXd(G_full.row(c).transpose())).transpose();
  }
  return out;
}

std::vector<NodeDeflection> BladeModel::deflections(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd Q = dofs_.expand(q);
  std::vector<NodeDeflection> out;
  const double e1 = case_.rotor.root_offset;
  auto node = [&](const Element& e, int end) {
    NodeDeflection d;
    const int base = end == 0 ? 0 : int(kNodeDofs) + int(kMidDofs);
    std::array<double, kNodeDofs> v;
    for (int i = 0; i < kNodeDofs; ++i) v[i] = Q(e.full[base + i]);
    if (end == 0 && e.junction) v = junction_map(v, e.junction_geometry);
    d.s = e.s0 + (end == 0 ? 0.0 : e.length);
    const Vec3<double> pos_local{(end == 0 ? 0.0 : e.length), 0.0, 0.0};
    const Vec3<double> p0 = mul(transpose(e.frame), pos_local);
    d.r = e1 + e.origin_blade[0] + p0[0];
    d.tip_part = e.tip;
    const Vec3<double> ub = mul(transpose(e.frame), Vec3<double>{v[kU], v[kV], v[kW]});
    d.u1 = ub[0], d.u2 = ub[1], d.u3 = ub[2];
    d.twist = v[kPhi];
    d.slope_flap = v[kWx];
    d.slope_lag = v[kVx];
    return d;
  };
  for (size_t i = 0; i < elements_.size(); ++i) {
    // the junction node is reported once, in the straight part's frame
    if (i == 0) out.push_back(node(elements_[i], 0));
    out.push_back(node(elements_[i], 1));
  }
  return out;
}

}  // namespace rota::beam
