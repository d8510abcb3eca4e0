#pragma once
// The generalized forces at one point of the elastic axis, conjugate to the local kinematic
// variables (beam_kinematics.hpp): elastic (strain energy of the section), inertial (d'Alembert
// forces of every point of the section in the rotating frame) and applied. The element
// integrates these against its shape functions; their derivatives give K, C and M.
#include <array>

#include "rota/beam/beam_kinematics.hpp"
#include "rota/beam/beam_section.hpp"
#include "rota/core/dual.hpp"
#include "rota/core/jet.hpp"

namespace rota::beam {

struct PointData {
  double x = 0.0;          // distance from the element's inboard node
  double radius = 0.0;     // undeformed distance from the rotor axis, along the rotating x axis
  double beta = 0.0;       // pretwist
  double tau0 = 0.0;       // pretwist rate
  BeamSection section;
  Vec3<double> origin{};   // element inboard node from the hub centre, element components
  Vec3<double> omega{};    // rotor angular velocity, element components
  Vec3<double> force{};    // applied distributed force per length, element components
  // Motion of the element frame beyond the steady spin: the blade pitching at theta_p(t) about
  // i_b through the root (docs/theory-beam.md §1), element components; all zero at constant pitch.
  Vec3<double> omega_dot{};             // rate of the components of omega (= angular acceleration)
  Vec3<double> accel_offset{};          // a_root - omega x (omega x root) - omega_dot x root
  Vec3<double> velocity_offset{};       // v_root - omega x root = -theta_p_dot i_b x root
  Vec3<double> velocity_offset_rate{};  // rate of its components
  Vec3<double> pitch_axis{};            // i_b
  double pitch_rate = 0.0, pitch_acceleration = 0.0;  // theta_p_dot, theta_p_ddot
};

// Section strains in the section solver's order, then the warping measures:
// [extension, shear_eta, shear_zeta, torsion, kappa2, kappa3, alpha', alpha - (tau - tau0)].
template <typename T>
std::array<T, 8> section_strains(const Locals<T>& k, const PointData& p) {
  const Deformation<T> d = deformation(k, p.beta, p.tau0);
  const T kt = d.twist - p.tau0;
  std::array<T, 8> s;
  s[0] = d.axial_strain + 0.5 * p.section.trapeze_radius2 * kt * kt;
  s[1] = k[kLge];
  s[2] = k[kLgz];
  s[3] = kt;
  // bending of the section = curvature of the tangent triad less the shear gradient (docs/theory-beam.md §2-3)
  s[4] = -(d.kappa_eta - k[kLgzx] - p.tau0 * k[kLge]);
  s[5] = d.kappa_zeta - k[kLgex] + p.tau0 * k[kLgz];
  s[6] = k[kLax];
  s[7] = k[kLa] - kt;
  return s;
}

// Strain energy density of the section.
template <typename T>
T strain_energy_density(const Locals<T>& k, const PointData& p) {
  const std::array<T, 8> s = section_strains(k, p);
  T w(0.0);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) w += 0.5 * p.section.stiffness(a, b) * s[a] * s[b];
  w += 0.5 * p.section.warping_stiffness * s[6] * s[6] + 0.5 * p.section.warping_shear * s[7] * s[7];
  return w;
}

// The section's position basis: a point (eta, zeta) with warping Psi sits at
// b0 + eta b1 + zeta b2 + Psi b3 (element components, from the hub centre).
template <typename T>
std::array<Vec3<T>, 4> section_basis(const Locals<T>& k, const PointData& p) {
  const Mat3<T> e = deformed_triad(k[kLux], k[kLvx], k[kLwx], k[kLp], p.beta);
  std::array<Vec3<T>, 4> b;
  b[0] = {p.origin[0] + p.x + k[kLu], p.origin[1] + k[kLv], p.origin[2] + k[kLw]};
  for (int i = 0; i < 3; ++i) {
    b[1][i] = k[kLge] * e[0][i] + e[1][i];
    b[2][i] = k[kLgz] * e[0][i] + e[2][i];
    b[3][i] = k[kLa] * e[0][i];
  }
  return b;
}


template <typename T>
Vec3<T> cross(const Vec3<double>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The section's mass moments over the position basis: M[j][l] = integral of rho c_j c_l, with
// c = (1, eta, zeta, Psi).
using SectionMass = std::array<std::array<double, 4>, 4>;
inline SectionMass section_mass(const BeamSection& s) {
  return {{{s.mass, s.mass * s.mass_offset[0], s.mass * s.mass_offset[1], 0.0},
           {s.mass * s.mass_offset[0], s.I_zetazeta, s.I_etazeta, 0.0},
           {s.mass * s.mass_offset[1], s.I_etazeta, s.I_etaeta, 0.0},
           {0.0, 0.0, 0.0, s.warping_mass}}};
}

// The section's position basis (b0 a position from the hub centre, b1..b3 directions) and the
// absolute accelerations of its parts, from a time jet through the kinematics.
template <typename T>
struct SectionMotion {
  std::array<Vec3<T>, 4> pos, acc;
};

template <typename T>
SectionMotion<T> section_motion(const Locals<T>& k, const Locals<T>& kd, const Locals<T>& kdd, const PointData& p) {
  using J = Jet<T>;
  Locals<J> kj;
  for (int i = 0; i < kLocals; ++i) kj[i] = J::motion(k[i], kd[i], kdd[i]);
  const std::array<Vec3<J>, 4> bj = section_basis(kj, p);
  SectionMotion<T> m;
  for (int j = 0; j < 4; ++j) {
    Vec3<T> vel, a;
    for (int i = 0; i < 3; ++i) {
      m.pos[j][i] = bj[j][i].c0;
      vel[i] = bj[j][i].rate();
      a[i] = bj[j][i].acceleration();
    }
    // absolute acceleration in the frame turning at omega (with angular acceleration omega_dot
    // when the blade pitches; the root is the pitch axis' fixed point)
    const Vec3<T> cv = cross(p.omega, vel);
    const Vec3<T> cp = cross(p.omega, m.pos[j]);
    const Vec3<T> ccp = cross(p.omega, cp);
    const Vec3<T> ap = cross(p.omega_dot, m.pos[j]);
    for (int i = 0; i < 3; ++i) m.acc[j][i] = a[i] + 2.0 * cv[i] + ccp[i] + ap[i];
    if (j == 0)
      for (int i = 0; i < 3; ++i) m.acc[j][i] += p.accel_offset[i];
  }
  return m;
}

// The d'Alembert force and moment (about the hub centre) of the section per unit span, element
// components: -integral of rho a and of rho X x a over the section (force summation, docs/theory-forward-flight.md §2).
template <typename T>
std::pair<Vec3<T>, Vec3<T>> section_inertia_loads(const SectionMotion<T>& m, const BeamSection& s) {
  const SectionMass M = section_mass(s);
  Vec3<T> F{T(0.0), T(0.0), T(0.0)}, Mo{T(0.0), T(0.0), T(0.0)};
  for (int j = 0; j < 4; ++j)
    for (int l = 0; l < 4; ++l) {
      if (M[j][l] == 0.0) continue;
      const Vec3<T>& a = m.acc[l];
      const Vec3<T>& x = m.pos[j];
      if (j == 0)
        for (int c = 0; c < 3; ++c) F[c] -= M[0][l] * a[c];
      Mo[0] -= M[j][l] * (x[1] * a[2] - x[2] * a[1]);
      Mo[1] -= M[j][l] * (x[2] * a[0] - x[0] * a[2]);
      Mo[2] -= M[j][l] * (x[0] * a[1] - x[1] * a[0]);
    }
  return {F, Mo};
}

// Generalized forces f_i = dW/dk_i + (inertia) - (applied), the integrand of the element residual.
template <typename T>
Locals<T> point_forces(const Locals<T>& k, const Locals<T>& kd, const Locals<T>& kdd, const PointData& p,
                       bool elastic = true, bool inertial = true) {
  using D = Dual<T, kLocals>;
  Locals<T> f;
  f.fill(T(0.0));
  Locals<D> kk;
  for (int i = 0; i < kLocals; ++i) kk[i] = D::variable(k[i], i);

  if (elastic) {
    const std::array<D, 8> s = section_strains(kk, p);
    std::array<T, 8> stress;
    for (int a = 0; a < 6; ++a) {
      T sum(0.0);
      for (int b = 0; b < 6; ++b) sum += p.section.stiffness(a, b) * s[b].v;
      stress[a] = sum;
    }
    stress[6] = p.section.warping_stiffness * s[6].v;
    stress[7] = p.section.warping_shear * s[7].v;
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < kLocals; ++i) f[i] += s[a].d[i] * stress[a];
  }

  const std::array<Vec3<D>, 4> b = section_basis(kk, p);  // values and d/dk
  if (inertial) {
    const SectionMotion<T> m = section_motion(k, kd, kdd, p);
    const SectionMass M = section_mass(p.section);
    for (int j = 0; j < 4; ++j)
      for (int l = 0; l < 4; ++l) {
        if (M[j][l] == 0.0) continue;
        for (int c = 0; c < 3; ++c)
          for (int i = 0; i < kLocals; ++i) f[i] += M[j][l] * m.acc[j][c] * b[l][c].d[i];
      }
  }
  for (int c = 0; c < 3; ++c)
    if (p.force[c] != 0.0)
      for (int i = 0; i < kLocals; ++i) f[i] -= p.force[c] * b[0][c].d[i];
  return f;
}

// Work-conjugate forces of a dead force F and a dead moment Mo (element components) applied at
// the elastic axis of a point: -(F . dR0/dk + Mo . dtheta/dk), dtheta the virtual rotation of
// the section: that of the tangent triad plus the shear rotation gamma_zeta e'_eta -
// gamma_eta e'_zeta (b1, b2 of section_basis), so that a moment on a shear-flexible section
// bends it without shearing it.
template <typename T>
Locals<T> point_load_forces(const Locals<T>& k, const PointData& p, const Vec3<double>& F,
                            const Vec3<double>& Mo) {
  using D = Dual<T, kLocals>;
  Locals<D> kk;
  for (int i = 0; i < kLocals; ++i) kk[i] = D::variable(k[i], i);
  const Mat3<D> e = deformed_triad(kk[kLux], kk[kLvx], kk[kLwx], kk[kLp], p.beta);
  Locals<T> f;
  f.fill(T(0.0));
  for (int i = 0; i < kLocals; ++i) {
    // dR0/dk: u, v, w directly
    f[i] -= F[0] * T(i == kLu ? 1.0 : 0.0) + F[1] * T(i == kLv ? 1.0 : 0.0) + F[2] * T(i == kLw ? 1.0 : 0.0);
    // virtual rotation: delta theta = 1/2 sum_j e'_j x delta e'_j
    Vec3<T> r{T(0.0), T(0.0), T(0.0)};
    for (int j = 0; j < 3; ++j) {
      const Vec3<T> ej{e[j][0].v, e[j][1].v, e[j][2].v};
      const Vec3<T> dj{e[j][0].d[i], e[j][1].d[i], e[j][2].d[i]};
      r[0] += 0.5 * (ej[1] * dj[2] - ej[2] * dj[1]);
      r[1] += 0.5 * (ej[2] * dj[0] - ej[0] * dj[2]);
      r[2] += 0.5 * (ej[0] * dj[1] - ej[1] * dj[0]);
    }
    for (int c = 0; c < 3; ++c) {
      if (i == kLgz) r[c] += e[1][c].v;
      if (i == kLge) r[c] -= e[2][c].v;
    }
    f[i] -= Mo[0] * r[0] + Mo[1] * r[1] + Mo[2] * r[2];
  }
  return f;
}

}  // namespace rota::beam
