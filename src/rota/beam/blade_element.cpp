#include "rota/beam/blade_element.hpp"

#include <cmath>
#include <stdexcept>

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

// The nonzeros of the shape matrix N, column by column: each local dof enters at most 3 local
// variables (a field's value and derivatives), the same at every point of every element.
struct ShapePattern {
  std::array<std::array<int, 3>, kElementDofs> rows{};
  std::array<int, kElementDofs> count{};
};

const ShapePattern& shape_pattern() {
  static const ShapePattern pattern = [] {
    ShapePattern s;
    // the union of the patterns at a few generic points (every entry shape_matrix sets)
    for (double xi : {0.1127, 0.5, 0.8873})
      for (double l : {0.37, 2.9}) {
        const ShapeMatrix N = shape_matrix(xi, l);
        for (int j = 0; j < kElementDofs; ++j)
          for (int i = 0; i < kLocals; ++i) {
            if (N(i, j) == 0.0) continue;
            bool known = false;
            for (int e = 0; e < s.count[j]; ++e) known = known || s.rows[j][e] == i;
            if (known) continue;
            if (s.count[j] == 3) throw std::logic_error("shape matrix: more than 3 nonzeros in a column");
            s.rows[j][s.count[j]++] = i;
          }
      }
    return s;
  }();
  return pattern;
}

// AT += w (N^T A N)^T for a point matrix A, with the sparsity of N.
void project_transposed(const ShapePattern& pat, const ShapeMatrix& N, double w, const LocalMat& A, ElementMatrix& AT) {
  Eigen::Matrix<double, kLocals, kElementDofs> AN;
  for (int j = 0; j < kElementDofs; ++j) {
    if (pat.count[j] == 0) {
      AN.col(j).setZero();
      continue;
    }
    AN.col(j) = (w * N(pat.rows[j][0], j)) * A.col(pat.rows[j][0]);
    for (int e = 1; e < pat.count[j]; ++e) AN.col(j) += (w * N(pat.rows[j][e], j)) * A.col(pat.rows[j][e]);
  }
  const Eigen::Matrix<double, kElementDofs, kLocals> ANt = AN.transpose();
  for (int i = 0; i < kElementDofs; ++i)
    for (int e = 0; e < pat.count[i]; ++e) AT.col(i) += N(pat.rows[i][e], i) * ANt.col(pat.rows[i][e]);
}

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
  // N^T K N with the sparsity of N (at most 3 nonzeros a column): A = K N column by column from
  // the columns of K, then the transposed product (N^T K N)^T = (K N)^T N column by column from
  // the rows of K N (contiguous in the transposed copy); the transposes are accumulated over the
  // Gauss points and turned back once.
  const ShapePattern& pat = shape_pattern();
  ElementMatrix KT = ElementMatrix::Zero(), CT, MT;
  if (need_damping_and_mass) CT.setZero(), MT.setZero();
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
    for (int j = 0; j < kElementDofs; ++j) {
      double s = 0.0;
      for (int e = 0; e < pat.count[j]; ++e) s += N(pat.rows[j][e], j) * pt.f(pat.rows[j][e]);
      t.r(j) += w * s;
    }
    project_transposed(pat, N, w, pt.K, KT);
    if (!need_damping_and_mass) continue;
    project_transposed(pat, N, w, pt.C, CT);
    project_transposed(pat, N, w, pt.M, MT);
  }
  t.K = KT.transpose();
  if (need_damping_and_mass) {
    t.C = CT.transpose();
    t.M = MT.transpose();
  }
  // the tip load (a follower or fixed load at the outboard node): nothing to add when it is zero
  const bool tip_load = tip_force[0] != 0.0 || tip_force[1] != 0.0 || tip_force[2] != 0.0 || tip_moment[0] != 0.0 ||
                        tip_moment[1] != 0.0 || tip_moment[2] != 0.0;
  if (tip_loaded && tip_load) {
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

ElementVector BladeModel::Element::static_residual(const ElementVector& q, const Vec3<double>& omega, double load,
                                                   const AirContext& air) const {
  const ShapePattern& pat = shape_pattern();
  ElementVector r = ElementVector::Zero();
  Locals<double> rest;
  rest.fill(0.0);
  for (size_t g = 0; g < points.size(); ++g) {
    const ShapeMatrix& N = shapes[g];
    const Locals<double> k = to_locals(N * q);
    const PointData p = with_load(points[g], omega, load);
    LocalVec f = point_forces_at_rest(k, p);
    if (air.aero) f += Eigen::Map<const LocalVec>(aero_point_forces(k, rest, rest, p, air_at(p, air), *air.aero).data());
    const double w = weights[g];
    for (int j = 0; j < kElementDofs; ++j) {
      double s = 0.0;
      for (int e = 0; e < pat.count[j]; ++e) s += N(pat.rows[j][e], j) * f(pat.rows[j][e]);
      r(j) += w * s;
    }
  }
  const bool tip_load = tip_force[0] != 0.0 || tip_force[1] != 0.0 || tip_force[2] != 0.0 || tip_moment[0] != 0.0 ||
                        tip_moment[1] != 0.0 || tip_moment[2] != 0.0;
  if (tip_loaded && tip_load) {
    const Locals<double> f = point_load_forces(to_locals(tip_shape * q), tip_point, scaled(tip_force, load),
                                               scaled(tip_moment, load));
    r.noalias() += tip_shape.transpose() * Eigen::Map<const LocalVec>(f.data());
  }
  return r;
}

}  // namespace rota::beam
