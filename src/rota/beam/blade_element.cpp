#include "rota/beam/blade_element.hpp"

#include <cmath>

#include "rota/beam/point_tangents.hpp"

namespace rota::beam {
namespace {

using Dual17 = Dual<double, kLocals>;
using LocalVec = Eigen::Matrix<double, kLocals, 1>;
using LocalMat = Eigen::Matrix<double, kLocals, kLocals>;

Locals<double> to_locals(const LocalVec& v) {
  Locals<double> k;
  for (int i = 0; i < kLocals; ++i) k[i] = v(i);
  return k;
}

PointData with_load(PointData p, const Vec3<double>& omega, double load) {
  p.omega = omega;
  for (double& f : p.force) f *= load;
  return p;
}

Vec3<double> scaled(const Vec3<double>& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

}  // namespace

ElementVector BladeModel::Element::residual(const ElementVector& q, const ElementVector& qd,
                                            const ElementVector& qdd, const Vec3<double>& omega,
                                            double load, const AirContext& air) const {
  ElementVector r = ElementVector::Zero();
  for (size_t g = 0; g < points.size(); ++g) {
    const ShapeMatrix& N = shapes[g];
    const Locals<double> k = to_locals(N * q), kd = to_locals(N * qd), kdd = to_locals(N * qdd);
    const PointData p = with_load(points[g], omega, load);
    const Locals<double> f = point_forces(k, kd, kdd, p);
    r.noalias() += weights[g] * N.transpose() * Eigen::Map<const LocalVec>(f.data());
    if (air.aero) {
      const Locals<double> fa = aero_point_forces(k, kd, kdd, p, air_at(p, air), *air.aero);
      r.noalias() += weights[g] * N.transpose() * Eigen::Map<const LocalVec>(fa.data());
    }
  }
  if (tip_loaded) {
    const Locals<double> f = point_load_forces(to_locals(tip_shape * q), tip_point, scaled(tip_force, load),
                                               scaled(tip_moment, load));
    r.noalias() += tip_shape.transpose() * Eigen::Map<const LocalVec>(f.data());
  }
  return r;
}

ElementTangents BladeModel::Element::tangents(const ElementVector& q, const Vec3<double>& omega, double load,
                                              bool need_damping_and_mass, const AirContext& air) const {
  ElementTangents t;
  for (size_t g = 0; g < points.size(); ++g) {
    const ShapeMatrix& N = shapes[g];
    const Locals<double> k = to_locals(N * q);
    const PointData p = with_load(points[g], omega, load);
    PointTangents pt = point_tangents(k, p, need_damping_and_mass);
    if (air.aero) {
      const AeroTangents at = aero_point_tangents(k, p, air_at(p, air), *air.aero, need_damping_and_mass);
      pt.f += at.f;
      pt.K += at.K;
      if (need_damping_and_mass) {
        pt.C += at.C;
        pt.M += at.M;
      }
    }
    const double w = weights[g];
    t.r.noalias() += w * N.transpose() * pt.f;
    const Eigen::Matrix<double, kLocals, kElementDofs> KN = pt.K * N;
    t.K.noalias() += w * N.transpose() * KN;
    if (!need_damping_and_mass) continue;
    t.C.noalias() += w * N.transpose() * (pt.C * N);
    t.M.noalias() += w * N.transpose() * (pt.M * N);
  }
  if (tip_loaded) {
    const LocalVec kv = tip_shape * q;
    Locals<Dual17> k;
    for (int i = 0; i < kLocals; ++i) k[i] = Dual17::variable(kv(i), i);
    const Locals<Dual17> f = point_load_forces(k, tip_point, scaled(tip_force, load), scaled(tip_moment, load));
    LocalMat dK;
    LocalVec fv;
    for (int i = 0; i < kLocals; ++i) {
      fv(i) = f[i].v;
      for (int j = 0; j < kLocals; ++j) dK(i, j) = f[i].d[j];
    }
    t.r.noalias() += tip_shape.transpose() * fv;
    t.K.noalias() += tip_shape.transpose() * dK * tip_shape;
  }
  return t;
}

AirAtPoint BladeModel::Element::air_at(const PointData& p, const AirContext& c) const {
  const aero::Inflow& in = c.inflow;
  const double OR = c.omega * c.radius, rr = p.radius / c.radius;
  const double cp = std::cos(in.azimuth), sp = std::sin(in.azimuth), mu = in.advance_ratio;
  const double lam = in.inflow_ratio * (1.0 + in.kx * rr * cp + in.ky * rr * sp);
  const double lam_rate = in.inflow_ratio * (-in.kx * rr * sp + in.ky * rr * cp);  // d lambda / d psi
  // free stream and inflow in the rotating frame, and the rate of those components (psi = Omega t)
  const Vec3<double> v{OR * mu * cp, -OR * mu * sp, -OR * lam};
  const Vec3<double> vd{-OR * c.omega * mu * sp, -OR * c.omega * mu * cp, -OR * c.omega * lam_rate};
  AirAtPoint a;
  a.velocity = mul(from_rotating, v);
  a.rate = mul(from_rotating, vd);
  const Vec3<double> turn = mul(from_rotating_rate, v);  // the frame pitching under the air
  for (int i = 0; i < 3; ++i) a.rate[i] += turn[i];
  a.reverse_region = rr + mu * sp < 0.0;
  return a;
}

}  // namespace rota::beam
