#include "rota/flight/rigid_trim.hpp"

#include <cmath>

#include "rota/aero/inflow.hpp"
#include "rota/flight/trim_equations.hpp"

namespace rota::flight {

double blade_element_ct_over_sigma(double a, double mu, double th0, double tw, double th1s, double lam) {
  return 0.5 * a * (th0 / 3.0 * (1.0 + 1.5 * mu * mu) + tw / 4.0 * (1.0 + mu * mu) + 0.5 * mu * th1s - 0.5 * lam);
}

Controls rigid_trim(const FlightCondition& fc, const RigidTrimInputs& in) {
  const double mu = fc.advance_ratio, a = in.lift_slope, tw = in.twist;
  Controls u;
  double ct = 0.0;
  if (fc.trim == TrimKind::propulsive) {
    const double W = fc.helicopter.weight_coefficient;
    u.shaft_angle = std::atan2(drag_coefficient(fc, 0.0), W);  // drag over weight; the H force comes later
    ct = W;
  } else {
    u.shaft_angle = fc.shaft_angle;
    ct = fc.ct_over_sigma * in.solidity;
  }
  if (fc.trim == TrimKind::controls) {
    u = fc.given;
    u.shaft_angle = fc.shaft_angle;
    u.inflow = aero::momentum_inflow(ct, mu, std::tan(u.shaft_angle));
    return u;
  }
  u.inflow = aero::momentum_inflow(ct, mu, std::tan(u.shaft_angle));
  // theta_0 (hub pitch of the twist line) from the thrust, theta_1s from beta_1c = 0, theta_1c
  // from beta_1s = 0 with the coning; a few passes settle the coupling
  double th0 = 0.0, th1s = 0.0, th1c = 0.0;
  for (int it = 0; it < 20; ++it) {
    th0 = (ct / in.solidity * 2.0 / a - tw / 4.0 * (1.0 + mu * mu) - 0.5 * mu * th1s + 0.5 * u.inflow) * 3.0 /
          (1.0 + 1.5 * mu * mu);
    th1s = -(8.0 / 3.0 * mu * th0 + 2.0 * mu * tw - 2.0 * mu * u.inflow) / (1.0 + 1.5 * mu * mu);
    const double beta0 = in.lock_number * (th0 / 8.0 * (1.0 + mu * mu) + tw / 10.0 * (1.0 + 5.0 / 6.0 * mu * mu) +
                                           mu * th1s / 6.0 - u.inflow / 6.0);
    th1c = 4.0 / 3.0 * mu * beta0 / (1.0 + 0.5 * mu * mu);
  }
  u.collective = th0 - in.pitch_offset;
  u.cyclic_cos = th1c;
  u.cyclic_sin = th1s;
  return u;
}

}  // namespace rota::flight
