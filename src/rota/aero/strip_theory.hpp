#pragma once
// Quasi-steady two-dimensional strip theory after Greenberg (C(k) = 1), in the implicit form of
// docs/theory-hover.md §1: the loads of one section per unit span from the velocity of its elastic
// axis relative to the air, resolved in the deformed section frame, and the section's pitch rates.
// Templated so that the aerodynamic tangents come from automatic differentiation.
#include <cmath>

#include "rota/aero/airfoil.hpp"

namespace rota::aero {

// Velocity of the section relative to the air in the deformed frame (e_x', e_eta', e_zeta').
template <typename T>
struct SectionFlow {
  T U_eta;       // chordwise, positive toward the leading edge (> 0 in normal flow)
  T U_zeta;      // normal to the chord, positive up (a blade moving up has U_zeta > 0)
  T U_zeta_dot;  // time derivative of the component U_zeta (contains the U theta_dot term)
  T theta_dot;   // pitch rate of the section, nose up
  T theta_ddot;  // pitch acceleration
  bool reversed = false;  // inside the reverse-flow region (set by the caller for ReverseFlow::circle)
};

template <typename T>
struct SectionLoads {
  T lift_circulatory, lift, drag, moment;  // L_c, L = L_c + L_nc, D, M about the elastic axis (nose up)
  T p_eta, p_zeta;                         // force per span along e_eta', e_zeta'
  bool reversed = false;
};

template <typename T>
SectionLoads<T> section_loads(const SectionFlow<T>& f, const Airfoil& af, double rho, bool apparent_mass = true,
                              ReverseFlow rule = ReverseFlow::pointwise) {
  using std::sqrt;
  const double b = af.semichord, a = af.lift_slope, xa = af.ac_offset;
  const double ah = (xa - 0.5 * b) / b;  // Theodorsen's elastic-axis position, semichords aft of mid-chord
  SectionLoads<T> L;
  const T UR2 = f.U_eta * f.U_eta + f.U_zeta * f.U_zeta;
  L.reversed = rule == ReverseFlow::pointwise ? f.U_eta < T(0.0) : rule == ReverseFlow::circle ? f.reversed : false;
  L.drag = rho * b * af.drag_coefficient * UR2;
  if (!(UR2 > T(0.0))) {  // no relative wind: no load
    L.lift_circulatory = L.lift = L.moment = L.p_eta = L.p_zeta = T(0.0);
    return L;
  }
  const T UR = sqrt(UR2);
  if (L.reversed) {
    L.lift_circulatory = L.lift = L.moment = T(0.0);
  } else {
    // circulatory lift at the aerodynamic centre: normal velocity at the 3/4-chord point
    L.lift_circulatory = rho * a * b * f.U_eta * (-f.U_zeta + (b - xa) * f.theta_dot);
    T lift_nc(0.0), moment_nc(0.0);
    if (apparent_mass) {
      lift_nc = rho * 0.5 * a * b * b * (-f.U_zeta_dot + (0.5 * b - xa) * f.theta_ddot);
      // Theodorsen's M_nc with h_ddot = -U_zeta_dot - U theta_dot and U -> U_eta' (pi -> a/2)
      moment_nc = rho * 0.5 * a * b * b *
                  (-b * ah * f.U_zeta_dot - 0.5 * b * f.U_eta * f.theta_dot - b * b * (0.125 + ah * ah) * f.theta_ddot);
    }
    L.lift = L.lift_circulatory + lift_nc;
    L.moment = 2.0 * rho * b * b * UR2 * af.moment_coefficient + xa * L.lift_circulatory + moment_nc;
  }
  // sin(alpha_A) = -U_zeta / U_R, cos(alpha_A) = U_eta / U_R (NASA CR-4665 Eqs. 5.33-5.35): the lift is normal
  // to the relative wind and the drag along it, also in reverse flow
  const T s = -f.U_zeta / UR, c = f.U_eta / UR;
  // ReverseFlow::none continues the attached-flow lift into the reverse-flow region the way the
  // classical closed forms do (thrust ~ U_T^2 theta - U_T U_P with U_T < 0): its direction taken as
  // in normal flow (|cos alpha_A|), where the turned relative wind would point it down
  const T cl = (rule == ReverseFlow::none && f.U_eta < T(0.0)) ? T(-1.0) * c : c;
  L.p_eta = L.lift * s - L.drag * c;
  L.p_zeta = L.lift * cl + L.drag * s;
  return L;
}

}  // namespace rota::aero
