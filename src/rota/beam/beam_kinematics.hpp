#pragma once
// Moderate-deflection beam kinematics, kept exact (docs/theory-beam.md §2): from the local
// values of the fields at a point of the elastic axis to the Euler angles of the deformed
// triad, the axial strain, the curvatures and the twist, and the deformed triad itself.
// Everything is templated on the scalar so that derivatives come from automatic differentiation.
#include <array>
#include <cmath>

#include "rota/beam/frames.hpp"

namespace rota::beam {

// The local kinematic variables at a point: field values and their x-derivatives.
enum Local {
  kLu = 0, kLux, kLuxx,   // axial displacement u
  kLv, kLvx, kLvxx,       // lag displacement v (along e_y, toward the leading edge)
  kLw, kLwx, kLwxx,       // flap displacement w (along e_z, up)
  kLp, kLpx,              // elastic twist phi
  kLge, kLgex,            // transverse shear gamma_x_eta
  kLgz, kLgzx,            // transverse shear gamma_x_zeta
  kLa, kLax,              // warping amplitude alpha
  kLocals
};
template <typename T>
using Locals = std::array<T, kLocals>;

template <typename T>
struct Deformation {
  T theta_x, theta_eta, theta_zeta;  // Euler angles (theta_x = phi)
  T axial_strain;                    // epsilon_xx of the elastic axis
  T twist;                           // tau (tau0 in the undeformed state)
  T kappa_eta, kappa_zeta;           // flap and lag curvatures of the tangent triad
};

// Tangent direction in the pretwisted (curvilinear) frame: R0' = (a1, a2, a3).
template <typename T>
Vec3<T> tangent_curvilinear(const T& ux, const T& vx, const T& wx, double beta) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  return {T(1.0) + ux, vx * cb + wx * sb, wx * cb - vx * sb};
}

template <typename T>
Deformation<T> deformation(const Locals<T>& k, double beta, double tau0) {
  using std::asin, std::atan2, std::cos, std::sin, std::sqrt;
  const double cb = std::cos(beta), sb = std::sin(beta);
  const Vec3<T> a = tangent_curvilinear(k[kLux], k[kLvx], k[kLwx], beta);
  // d/dx of the curvilinear components (the frame itself turns at tau0)
  const T a1x = k[kLuxx];
  const T a2x = k[kLvxx] * cb + k[kLwxx] * sb + tau0 * a[2];
  const T a3x = k[kLwxx] * cb - k[kLvxx] * sb - tau0 * a[1];
  const T r12 = a[0] * a[0] + a[1] * a[1];
  const T L = sqrt(r12 + a[2] * a[2]);
  const T Lx = (a[0] * a1x + a[1] * a2x + a[2] * a3x) / L;

  Deformation<T> d;
  // L - 1 without cancellation: (L^2 - 1) / (L + 1), so that EA x strain carries no round-off
  const T L2m1 = k[kLux] * (2.0 + k[kLux]) + a[1] * a[1] + a[2] * a[2];
  d.axial_strain = L2m1 / (L + 1.0);
  d.theta_zeta = atan2(a[1], a[0]);
  const T tz_x = (a[0] * a2x - a[1] * a1x) / r12;
  const T s_eta = -a[2] / L;  // sin(theta_eta)
  d.theta_eta = asin(s_eta);
  const T c_eta = sqrt(r12) / L;  // cos(theta_eta) >= 0
  const T te_x = -((a3x * L - a[2] * Lx) / (L * L)) / c_eta;
  d.theta_x = k[kLp];
  const T tx_x = k[kLpx];

  const T ca = cos(d.theta_x), sa = sin(d.theta_x);
  const T cz = cos(d.theta_zeta), sz = sin(d.theta_zeta);
  // [kappa] = ([T_dc]_x + [T_dc][K0]) [T_dc]^T, in closed form (docs/theory-beam.md §2)
  d.twist = tx_x - tz_x * s_eta + tau0 * c_eta * cz;
  d.kappa_eta = -(te_x * ca + tz_x * sa * c_eta + tau0 * (-ca * sz + sa * s_eta * cz));
  d.kappa_zeta = -te_x * sa + tz_x * ca * c_eta + tau0 * (sa * sz + ca * s_eta * cz);
  return d;
}

// Deformed triad (e'_x, e'_eta, e'_zeta) in element components: the rows of
// [T_de] = [T_dc(phi, theta_eta, theta_zeta)][T_ce(beta)]. Needs only u', v', w' and phi.
template <typename T>
Mat3<T> deformed_triad(const T& ux, const T& vx, const T& wx, const T& phi, double beta) {
  using std::asin, std::atan2, std::sqrt;
  const Vec3<T> a = tangent_curvilinear(ux, vx, wx, beta);
  const T L = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const T tz = atan2(a[1], a[0]);
  const T te = asin(-a[2] / L);
  return mul(euler_rotation(phi, te, tz), to_scalar<T>(pretwist_rotation(beta)));
}

}  // namespace rota::beam
