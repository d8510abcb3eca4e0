#pragma once
// The aerodynamic generalized forces at one point of the elastic axis (docs/theory-hover.md §1): the
// velocity of the deformed elastic axis relative to the air and the section's pitch rates come
// from time jets through the same kinematics as the inertia, the strip theory gives the loads per
// span, and their virtual work through the point's displacement and rotation gives the forces
// conjugate to the local kinematic variables. Tangents (K, C, M) by automatic differentiation.
#include "rota/aero/strip_theory.hpp"
#include "rota/beam/beam_point.hpp"
#include "rota/beam/point_tangents.hpp"

namespace rota::beam {

// The air at a point, element components: velocity V_A and the rate of its rotating-frame
// components (NASA CR-4665 Eqs. 5.15, 5.20), already scaled with the rotor speed.
struct AirAtPoint {
  Vec3<double> velocity{}, rate{};
  bool reverse_region = false;  // inside the a-priori reverse-flow circle
};

// The loads of the section at rest or in motion, and the flow that made them (for outputs/tests).
template <typename T>
struct PointAirloads {
  aero::SectionFlow<T> flow;
  aero::SectionLoads<T> loads;
  Vec3<T> force;   // per span, element components
  Vec3<T> moment;  // per span, element components (about the deformed axis e_x')
};

// Triad locals the loads depend on, besides the displacements u, v, w.
constexpr std::array<int, 7> kAeroIdx{kLu, kLux, kLv, kLvx, kLw, kLwx, kLp};

template <typename T>
PointAirloads<T> point_airloads(const Locals<T>& k, const Locals<T>& kd, const Locals<T>& kdd, const PointData& p,
                                const AirAtPoint& air, const aero::AeroInput& a) {
  using J = Jet<T>;
  auto jet = [&](int i) { return J::motion(k[i], kd[i], kdd[i]); };
  const Mat3<J> e = deformed_triad(jet(kLux), jet(kLvx), jet(kLwx), jet(kLp), p.beta);
  const Vec3<J> pos{jet(kLu) + (p.origin[0] + p.x), jet(kLv) + p.origin[1], jet(kLw) + p.origin[2]};
  // velocity of the elastic axis relative to the air, and the rate of its components (5.19)
  Vec3<T> U, Ud;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, l = (i + 2) % 3;
    const T om_x_pos = p.omega[j] * pos[l].c0 - p.omega[l] * pos[j].c0;
    const T om_x_vel = p.omega[j] * pos[l].rate() - p.omega[l] * pos[j].rate();
    const T omd_x_pos = p.omega_dot[j] * pos[l].c0 - p.omega_dot[l] * pos[j].c0;
    U[i] = pos[i].rate() + om_x_pos + p.velocity_offset[i] - air.velocity[i];
    Ud[i] = pos[i].acceleration() + om_x_vel + omd_x_pos + p.velocity_offset_rate[i] - air.rate[i];
  }
  PointAirloads<T> r;
  aero::SectionFlow<T>& f = r.flow;
  f.U_eta = f.U_zeta = f.U_zeta_dot = f.theta_dot = f.theta_ddot = T(0.0);
  for (int i = 0; i < 3; ++i) {
    f.U_eta += e[1][i].c0 * U[i];
    f.U_zeta += e[2][i].c0 * U[i];
    f.U_zeta_dot += e[2][i].rate() * U[i] + e[2][i].c0 * Ud[i];
    // rotation rate of the section about e_x' relative to the rotating frame: e_eta'_dot . e_zeta'
    f.theta_dot += e[1][i].rate() * e[2][i].c0;
    f.theta_ddot += e[1][i].acceleration() * e[2][i].c0 + e[1][i].rate() * e[2][i].rate();
    // the control pitch rate about i_b, projected on the section axis (NASA CR-4665 Eqs. 5.24-5.29)
    f.theta_dot += p.pitch_rate * p.pitch_axis[i] * e[0][i].c0;
    f.theta_ddot += p.pitch_acceleration * p.pitch_axis[i] * e[0][i].c0 + p.pitch_rate * p.pitch_axis[i] * e[0][i].rate();
  }
  f.reversed = air.reverse_region;
  r.loads = aero::section_loads(f, a.airfoil, a.air_density, a.apparent_mass, a.reverse_flow);
  for (int i = 0; i < 3; ++i) {
    r.force[i] = r.loads.p_eta * e[1][i].c0 + r.loads.p_zeta * e[2][i].c0;
    r.moment[i] = r.loads.moment * e[0][i].c0;
  }
  return r;
}

// Generalized forces (residual convention: minus the virtual work) of the airloads at a point.
template <typename T>
Locals<T> aero_generalized_forces(const PointAirloads<T>& r, const Locals<T>& k, const PointData& p) {
  Locals<T> f;
  f.fill(T(0.0));
  f[kLu] = -r.force[0];
  f[kLv] = -r.force[1];
  f[kLw] = -r.force[2];
  // virtual rotation about e_x' of the section: delta(e_eta') . e_zeta', over the triad variables
  using D = Dual<T, 4>;
  const std::array<int, 4> tv{kLux, kLvx, kLwx, kLp};
  std::array<D, 4> x;
  for (int i = 0; i < 4; ++i) x[i] = D::variable(k[tv[i]], i);
  const Mat3<D> e = deformed_triad(x[0], x[1], x[2], x[3], p.beta);
  for (int i = 0; i < 4; ++i) {
    T twist(0.0);
    for (int c = 0; c < 3; ++c) twist += e[1][c].d[i] * e[2][c].v;
    f[tv[i]] -= r.loads.moment * twist;
  }
  return f;
}

template <typename T>
Locals<T> aero_point_forces(const Locals<T>& k, const Locals<T>& kd, const Locals<T>& kdd, const PointData& p,
                            const AirAtPoint& air, const aero::AeroInput& a) {
  return aero_generalized_forces(point_airloads(k, kd, kdd, p, air, a), k, p);
}

struct AeroTangents {
  LocalVector f;
  LocalMatrix K, C, M;  // d f / d k, d k_dot, d k_ddot
};

// The aerodynamic point forces at rest (k_dot = k_ddot = 0) and their exact derivatives.
AeroTangents aero_point_tangents(const Locals<double>& k, const PointData& p, const AirAtPoint& air,
                                 const aero::AeroInput& a, bool need_damping_and_mass);

}  // namespace rota::beam
