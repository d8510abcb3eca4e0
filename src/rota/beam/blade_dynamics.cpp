// The blade's residual and root loads at a moving state (forward flight), written once for any
// scalar: double for values, dual numbers seeded along given directions for exact directional
// derivatives (the harmonic-balance Jacobian and the Floquet linearization).
#include <cmath>

#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/core/dual.hpp"
#include "rota/core/jet.hpp"

namespace rota::beam {
namespace {

// Derivative directions per pass: an element's directions are split into passes of these
// sizes (the cost of a pass grows with its size plus one for the value; passes of more than ~12
// directions run slower per direction). 8 + 8 + 8 = 24 directions (modes alone) take 12 + 12,
// 33 (8 modes and an element's 3 axial dofs, each in q, q_dot, q_ddot) 11 + 11 + 11.
constexpr std::array<int, 3> kPassSizes = {8, 11, 12};

template <typename T>
Vec3<T> cross_t(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <typename T>
Vec3<T> rotate_back(const Mat3<double>& A, const Vec3<T>& x) {  // A^T x
  Vec3<T> y;
  for (int i = 0; i < 3; ++i) y[i] = A[0][i] * x[0] + A[1][i] * x[1] + A[2][i] * x[2];
  return y;
}

// One element's residual contributions (at its local dofs, through the junction map for the tip's
// first element) and its share of the root loads (rotating hub frame): the value and, for a dual
// scalar, the directional derivatives of whatever directions its local dofs were seeded with.
template <typename T>
void element_motion(const BladeModel::Element& e, const Vec3<double>& om, double load, const AirContext& air,
                    std::array<T, kElementDofs> q, std::array<T, kElementDofs> qd, std::array<T, kElementDofs> qdd,
                    std::array<T, kElementDofs>& r, std::array<T, 6>& root) {
  using DN = Dual<T, kNodeDofs>;
  std::array<std::array<T, kNodeDofs>, kNodeDofs> L{};
  if (e.junction) {
    using J = Jet<DN>;
    std::array<J, kNodeDofs> in;
    for (int i = 0; i < kNodeDofs; ++i) in[i] = J::motion(DN::variable(q[i], i), DN(qd[i]), DN(qdd[i]));
    const std::array<J, kNodeDofs> out = junction_map(in, e.junction_geometry);
    for (int i = 0; i < kNodeDofs; ++i) {
      q[i] = out[i].c0.v, qd[i] = out[i].rate().v, qdd[i] = out[i].acceleration().v;
      for (int j = 0; j < kNodeDofs; ++j) L[i][j] = out[i].c0.d[j];
    }
  }
  r.fill(T(0.0));
  Vec3<T> F{T(0.0), T(0.0), T(0.0)}, Mo{T(0.0), T(0.0), T(0.0)};  // element components
  auto locals = [](const ShapeMatrix& N, const std::array<T, kElementDofs>& x) {
    Locals<T> k;
    for (int i = 0; i < kLocals; ++i) {
      T s(0.0);
      for (int j = 0; j < kElementDofs; ++j)
        if (N(i, j) != 0.0) s += N(i, j) * x[j];
      k[i] = s;
    }
    return k;
  };
  auto scatter = [&](const ShapeMatrix& N, const Locals<T>& f, double w) {
    for (int j = 0; j < kElementDofs; ++j)
      for (int i = 0; i < kLocals; ++i)
        if (N(i, j) != 0.0) r[j] += (w * N(i, j)) * f[i];
  };
  for (size_t g = 0; g < e.points.size(); ++g) {
    const ShapeMatrix& N = e.shapes[g];
    const Locals<T> k = locals(N, q), kd = locals(N, qd), kdd = locals(N, qdd);
    PointData p = e.points[g];
    p.omega = om;
    for (double& f : p.force) f *= load;
    const double w = e.weights[g];
    scatter(N, point_forces(k, kd, kdd, p), w);
    // force summation: d'Alembert loads, the applied distributed force, the airloads
    const SectionMotion<T> m = section_motion(k, kd, kdd, p);
    auto [Fi, Mi] = section_inertia_loads(m, p.section);
    const Vec3<T> Fp{T(p.force[0]), T(p.force[1]), T(p.force[2])};
    const Vec3<T> arm = cross_t(m.pos[0], Fp);
    for (int c = 0; c < 3; ++c) Fi[c] += Fp[c], Mi[c] += arm[c];
    if (air.aero) {
      const PointAirloads<T> a = point_airloads(k, kd, kdd, p, e.air_at(p, air), *air.aero);
      scatter(N, aero_generalized_forces(a, k, p), w);
      const Vec3<T> am = cross_t(m.pos[0], a.force);
      for (int c = 0; c < 3; ++c) Fi[c] += a.force[c], Mi[c] += am[c] + a.moment[c];
    }
    for (int c = 0; c < 3; ++c) F[c] += w * Fi[c], Mo[c] += w * Mi[c];
  }
  if (e.tip_loaded) {
    const Locals<T> k = locals(e.tip_shape, q);
    const Vec3<double> Ft{e.tip_force[0] * load, e.tip_force[1] * load, e.tip_force[2] * load};
    const Vec3<double> Mt{e.tip_moment[0] * load, e.tip_moment[1] * load, e.tip_moment[2] * load};
    scatter(e.tip_shape, point_load_forces(k, e.tip_point, Ft, Mt), 1.0);
    const Vec3<T> pos{k[kLu] + (e.tip_point.origin[0] + e.tip_point.x), k[kLv] + e.tip_point.origin[1],
                      k[kLw] + e.tip_point.origin[2]};
    const Vec3<T> Fv{T(Ft[0]), T(Ft[1]), T(Ft[2])};
    const Vec3<T> arm = cross_t(pos, Fv);
    for (int c = 0; c < 3; ++c) F[c] += Fv[c], Mo[c] += arm[c] + Mt[c];
  }
  if (e.junction) {
    std::array<T, kNodeDofs> head;
    for (int j = 0; j < kNodeDofs; ++j) {
      T s(0.0);
      for (int i = 0; i < kNodeDofs; ++i) s += L[i][j] * r[i];
      head[j] = s;
    }
    for (int j = 0; j < kNodeDofs; ++j) r[j] = head[j];
  }
  const Vec3<T> Fr = rotate_back(e.from_rotating, F), Mr = rotate_back(e.from_rotating, Mo);
  for (int c = 0; c < 3; ++c) root[c] = Fr[c], root[3 + c] = Mr[c];
}

}  // namespace

template <typename T>
void BladeModel::evaluate_full(const std::vector<T>& Q, const std::vector<T>& Qd, const std::vector<T>& Qdd,
                               std::vector<T>& R, std::array<T, 6>& root) const {
  R.assign(dofs_.full_count, T(0.0));
  root.fill(T(0.0));
  const AirContext air = air_context(true);
  for (const Element& e : elements_) {
    std::array<T, kElementDofs> q, qd, qdd, r;
    for (int i = 0; i < kElementDofs; ++i) q[i] = Q[e.full[i]], qd[i] = Qd[e.full[i]], qdd[i] = Qdd[e.full[i]];
    std::array<T, 6> re;
    element_motion(e, mul(e.frame, scaled_omega(dofs_.omega_blade)), load_factor_, air, q, qd, qdd, r, re);
    for (int i = 0; i < kElementDofs; ++i) R[e.full[i]] += r[i];
    for (int c = 0; c < 6; ++c) root[c] += re[c];
  }
}

MotionEvaluation BladeModel::evaluate_motion(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& qdd, const Eigen::MatrixXd& dq,
                                             const Eigen::MatrixXd& dqd, const Eigen::MatrixXd& dqdd) const {
  const Eigen::VectorXd Q = dofs_.expand(q), Qd = dofs_.expand(qd), Qdd = dofs_.expand(qdd);
  const int nf = dofs_.full_count;
  MotionEvaluation out;
  {
    std::vector<double> a(Q.data(), Q.data() + nf), b(Qd.data(), Qd.data() + nf), c(Qdd.data(), Qdd.data() + nf);
    std::vector<double> R;
    std::array<double, 6> root;
    evaluate_full(a, b, c, R, root);
    out.residual = dofs_.reduce(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(R.data(), nf)));
    for (const RootSpring& sp : dofs_.springs) out.residual(sp.dof) += sp.stiffness * q(sp.dof) + sp.damping * qd(sp.dof);
    for (int c3 = 0; c3 < 3; ++c3) out.root.force(c3) = root[c3], out.root.moment(c3) = root[3 + c3];
  }
  const int nd = int(std::max({dq.cols(), dqd.cols(), dqdd.cols()}));
  out.d_residual = Eigen::MatrixXd::Zero(n_free_, nd);
  out.d_root = Eigen::MatrixXd::Zero(6, nd);
  if (nd == 0) return out;
  // The directions on the full dofs. Element by element, only the directions that do not vanish
  // on its local dofs are seeded (a unit axial-dof direction touches one or two elements): the
  // others' derivatives of that element are exactly zero. Every direction's derivative is the
  // same arithmetic as seeding all elements with it (forward AD: the directions do not mix).
  auto expanded = [&](const Eigen::MatrixXd& D) {
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(nf, nd);
    for (int j = 0; j < int(D.cols()); ++j) F.col(j) = dofs_.expand(D.col(j));
    return F;
  };
  const Eigen::MatrixXd Dq = expanded(dq), Dqd = expanded(dqd), Dqdd = expanded(dqdd);
  Eigen::MatrixXd Rd = Eigen::MatrixXd::Zero(nf, nd);
  const AirContext air = air_context(true);
  std::vector<int> dirs;
  dirs.reserve(nd);
  // plan[n]: the size of the first pass for n directions, by the least cost: a pass of K costs
  // K + 2 (the derivatives, the value, the seeding and scatter)
  std::vector<int> plan(nd + 1, kPassSizes[0]);
  {
    std::vector<double> cost(nd + 1, 0.0);
    for (int n = 1; n <= nd; ++n) {
      cost[n] = 1e300;
      for (int K : kPassSizes) {
        const double c = K + 2.0 + cost[std::max(0, n - K)];
        if (c < cost[n]) cost[n] = c, plan[n] = K;
      }
    }
  }
  for (const Element& e : elements_) {
    dirs.clear();
    for (int j = 0; j < nd; ++j)
      for (int i = 0; i < kElementDofs; ++i) {
        const int k = e.full[i];
        if (Dq(k, j) != 0.0 || Dqd(k, j) != 0.0 || Dqdd(k, j) != 0.0) {
          dirs.push_back(j);
          break;
        }
      }
    const Vec3<double> om = mul(e.frame, scaled_omega(dofs_.omega_blade));
    auto pass = [&]<int K>(std::integral_constant<int, K>, int c0) {
      using D = Dual<double, K>;
      const int nc = std::min(K, int(dirs.size()) - c0);
      std::array<D, kElementDofs> x, xd, xdd, r;
      for (int i = 0; i < kElementDofs; ++i) {
        const int k = e.full[i];
        x[i] = D(Q(k)), xd[i] = D(Qd(k)), xdd[i] = D(Qdd(k));
        for (int c = 0; c < nc; ++c) {
          const int j = dirs[c0 + c];
          x[i].d[c] = Dq(k, j), xd[i].d[c] = Dqd(k, j), xdd[i].d[c] = Dqdd(k, j);
        }
      }
      std::array<D, 6> re;
      element_motion(e, om, load_factor_, air, x, xd, xdd, r, re);
      for (int c = 0; c < nc; ++c) {
        const int j = dirs[c0 + c];
        for (int i = 0; i < kElementDofs; ++i) Rd(e.full[i], j) += r[i].d[c];
        for (int r6 = 0; r6 < 6; ++r6) out.d_root(r6, j) += re[r6].d[c];
      }
    };
    for (int c0 = 0; c0 < int(dirs.size());) {
      const int K = plan[dirs.size() - c0];
      if (K == kPassSizes[0]) pass(std::integral_constant<int, kPassSizes[0]>{}, c0);
      else if (K == kPassSizes[1]) pass(std::integral_constant<int, kPassSizes[1]>{}, c0);
      else pass(std::integral_constant<int, kPassSizes[2]>{}, c0);
      c0 += K;
    }
  }
  for (int j = 0; j < nd; ++j) {
    out.d_residual.col(j) = dofs_.reduce(Eigen::VectorXd(Rd.col(j)));
    for (const RootSpring& sp : dofs_.springs)
      out.d_residual(sp.dof, j) += sp.stiffness * (dq.cols() ? dq(sp.dof, j) : 0.0) +
                                   sp.damping * (dqd.cols() ? dqd(sp.dof, j) : 0.0);
  }
  return out;
}

RootLoads BladeModel::root_loads(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
  return evaluate_motion(q, qd, qdd).root;
}

}  // namespace rota::beam
