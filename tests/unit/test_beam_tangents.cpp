// The beam element's tangents: the fast chain-rule tangents against the automatic derivative of
// the one residual, and the assembled K, C, M of a swept, pretwisted, preconed, anisotropic
// rotating blade against central finite differences of the residual.
#include <gtest/gtest.h>

#include <random>

#include "rota/beam/blade_model.hpp"
#include "rota/structure/static_equilibrium.hpp"
#include "../beam_support.hpp"
#include "rota/beam/point_tangents.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

// A fully coupled, positive definite section (every coupling term present).
BeamSection coupled_section() {
  BeamSection s;
  Matrix6 K;
  K << 3e4, 50, -40, 300, 120, -90,  //
      50, 900, 20, 15, 10, -6,       //
      -40, 20, 600, -12, 8, 5,       //
      300, 15, -12, 60, 9, 4,        //
      120, 10, 8, 9, 110, 7,         //
      -90, -6, 5, 4, 7, 400;
  s.stiffness = K;
  s.mass = 1.3;
  s.mass_offset = {0.012, -0.004};
  s.I_etaeta = 2e-4;
  s.I_zetazeta = 9e-4;
  s.I_etazeta = 5e-5;
  s.warping_stiffness = 0.02;
  s.warping_shear = 20.0;
  s.warping_mass = 1e-6;
  s.trapeze_radius2 = 0.004;
  return s;
}

StructuralCase swept_case() {
  StructuralCase c;
  c.rotor.radius = 2.0;
  c.rotor.root_offset = 0.15;
  c.rotor.rpm = 300;
  c.rotor.precone_deg = 2.5;
  c.rotor.collective_deg = 8.0;
  c.blade.elements = 5;
  c.blade.pretwist = {{0.15, 0.0}, {2.0, -12.0}};
  c.blade.stations = {{0.15, coupled_section(), "a"}, {2.0, coupled_section() * 0.8, "b"}};
  c.blade.tip = {0.3, 25.0, 10.0, 2};
  c.loads.tip_force = {5.0, -3.0, 8.0};
  c.loads.tip_moment = {0.7, 0.2, -0.4};
  c.loads.distributed_force = {0.0, 1.0, 2.0};
  return c;
}


double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

// point_tangents (hand chain rule over AD of the kinematic maps) equals the plain forward AD of
// point_forces to round-off.
TEST(BeamTangents, PointTangentsEqualAutomaticDerivativeOfPointForces) {
  PointData p;
  p.x = 0.13;
  p.beta = 0.3;
  p.tau0 = -0.2;
  p.section = coupled_section();
  p.origin = {0.4, 0.01, -0.02};
  p.omega = {0.5, 2.0, 30.0};
  p.force = {1.0, 2.0, -3.0};
  const Eigen::VectorXd kv = test::random_state(kLocals, 0.08, 7);
  Locals<double> k;
  for (int i = 0; i < kLocals; ++i) k[i] = kv(i);
  const PointTangents t = point_tangents(k, p, true);

  using D = Dual<double, kLocals>;
  Locals<D> kk, zero;
  zero.fill(D(0.0));
  for (int i = 0; i < kLocals; ++i) kk[i] = D::variable(k[i], i);
  Locals<D> kc, rate;
  for (int i = 0; i < kLocals; ++i) kc[i] = D(k[i]), rate[i] = D::variable(0.0, i);
  const Locals<D> fk = point_forces(kk, zero, zero, p);
  const Locals<D> fc = point_forces(kc, rate, zero, p);
  const Locals<D> fm = point_forces(kc, zero, rate, p);
  LocalMatrix K, C, M;
  LocalVector f;
  for (int i = 0; i < kLocals; ++i) {
    f(i) = fk[i].v;
    for (int j = 0; j < kLocals; ++j) K(i, j) = fk[i].d[j], C(i, j) = fc[i].d[j], M(i, j) = fm[i].d[j];
  }
  EXPECT_LT((t.f - f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(rel_diff(t.K, K), 1e-11);
  EXPECT_LT(rel_diff(t.C, C), 1e-12);
  EXPECT_LT(rel_diff(t.M, M), 1e-12);
}

// Assembled tangents (with the nonlinear sweep junction, root constraints and tip loads) against
// central differences of the residual. K: step 1e-6 on states of size 0.03, difference error
// about h^2 |R'''| ~ 1e-10 relative, round-off about 1e-16 |R| / h ~ 1e-7 of the largest entry.
// C and M: the residual is quadratic in the rates and linear in the accelerations, so central
// differences are exact for any step; a large step (0.01) keeps the round-off at ~1e-9 of the largest entry.
TEST(BeamTangents, AssembledTangentsMatchCentralDifferences) {
  const BladeModel model(swept_case());
  const int n = model.dofs();
  const Eigen::VectorXd q = test::random_state(n, 0.03, 11);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const Tangents t = model.tangents(q);
  const double h = 1e-6;
  Eigen::MatrixXd K(n, n), C(n, n), M(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = h;
    K.col(j) = (model.residual(q + e, z, z) - model.residual(q - e, z, z)) / (2 * h);
    const Eigen::VectorXd big = e * (1e-2 / h);
    C.col(j) = (model.residual(q, big, z) - model.residual(q, -big, z)) / 2e-2;
    M.col(j) = (model.residual(q, z, big) - model.residual(q, z, -big)) / 2e-2;
  }
  EXPECT_LT(rel_diff(t.K, K), 1e-6);
  EXPECT_LT(rel_diff(t.C, C), 1e-8);
  EXPECT_LT(rel_diff(t.M, M), 1e-8);
  EXPECT_LT(rel_diff(model.stiffness(q), K), 1e-6);
}

// At an equilibrium of conservative loads (centrifugal, elastic, dead forces) the stiffness is
// the Hessian of a potential: symmetric. M is symmetric, the Coriolis matrix skew-symmetric.
TEST(BeamTangents, SymmetricStiffnessAndSkewCoriolisAtEquilibrium) {
  StructuralCase c = swept_case();
  c.loads.tip_moment = Eigen::Vector3d::Zero();  // a dead moment is not conservative
  const BladeModel model(c);
  const structure::StaticResult eq = structure::solve_static(model);
  const Tangents t = model.tangents(eq.q);
  const double k = t.K.cwiseAbs().maxCoeff(), m = t.M.cwiseAbs().maxCoeff(), g = t.C.cwiseAbs().maxCoeff();
  EXPECT_LT((t.K - t.K.transpose()).cwiseAbs().maxCoeff() / k, 1e-9);
  EXPECT_LT((t.M - t.M.transpose()).cwiseAbs().maxCoeff() / m, 1e-12);
  EXPECT_LT((t.C + t.C.transpose()).cwiseAbs().maxCoeff() / g, 1e-12);
  EXPECT_GT(g, 0.0);
}

// Free vibration of the linearized rotating blade conserves E = (x'Mx' + x'Kx)/2 (the Coriolis
// forces do no work). Implicit midpoint conserves quadratic invariants of a linear system
// exactly, so any drift beyond round-off would come from an asymmetric K or M or a non-skew C.
TEST(BeamTangents, LinearFreeVibrationConservesEnergy) {
  StructuralCase c = swept_case();
  c.loads = {};
  const BladeModel model(c);
  const structure::StaticResult eq = structure::solve_static(model);
  Tangents t = model.tangents(eq.q);
  const int n = model.dofs();
  // a well-conditioned mass: the massless dofs get a small inertia (does not affect the check)
  Eigen::MatrixXd M = 0.5 * (t.M + t.M.transpose());
  M.diagonal().array() += 1e-6 * M.diagonal().maxCoeff();
  const Eigen::MatrixXd K = 0.5 * (t.K + t.K.transpose()), G = 0.5 * (t.C - t.C.transpose());
  Eigen::VectorXd x = test::random_state(n, 1e-3, 5), v = Eigen::VectorXd::Zero(n);
  auto energy = [&] { return 0.5 * v.dot(M * v) + 0.5 * x.dot(K * x); };
  const double E0 = energy();
  const double dt = 2e-4;
  // midpoint: M (v1 - v0)/dt + G (v0 + v1)/2 + K (x0 + x1)/2 = 0, x1 = x0 + dt (v0 + v1)/2
  const Eigen::MatrixXd A = M / dt + 0.5 * G + 0.25 * dt * K;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  for (int s = 0; s < 400; ++s) {
    const Eigen::VectorXd rhs = M / dt * v - 0.5 * G * v - K * (x + 0.25 * dt * v);
    const Eigen::VectorXd v1 = lu.solve(rhs);
    x += 0.5 * dt * (v + v1);
    v = v1;
  }
  EXPECT_NEAR(energy() / E0, 1.0, 1e-9);
}
