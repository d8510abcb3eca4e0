#pragma once
// The flight condition and the rotor controls of forward flight (docs/theory-hover.md §2; docs/theory-forward-flight.md §5): the advance
// ratio, the helicopter the rotor carries (weight, parasite drag, centre of gravity), and the trim
// variables theta_0, theta_1c, theta_1s, alpha_R and lambda.
#include <cmath>

#include "rota/beam/blade_model.hpp"

namespace rota::flight {

// Trim variables. The pitch of the blade at azimuth psi is
// theta_p = theta_0 + theta_1c cos psi + theta_1s sin psi (psi = 0 over the tail, rotation
// counter-clockwise seen from above); alpha_R > 0 tilts the shaft forward; lambda > 0 is down
// through the disk (lambda = mu tan alpha_R + induced).
struct Controls {
  double collective = 0.0;   // theta_0, rad (root pitch; the pretwist comes on top)
  double cyclic_cos = 0.0;   // theta_1c, rad
  double cyclic_sin = 0.0;   // theta_1s, rad
  double shaft_angle = 0.0;  // alpha_R, rad
  double inflow = 0.0;       // lambda

  // The pitch, its rate and acceleration in time at azimuth psi of a rotor turning at omega.
  beam::PitchMotion pitch(double psi, double omega) const {
    const double c = std::cos(psi), s = std::sin(psi);
    return {collective + cyclic_cos * c + cyclic_sin * s, omega * (-cyclic_cos * s + cyclic_sin * c),
            omega * omega * (-cyclic_cos * c - cyclic_sin * s)};
  }
};

enum class TrimKind {
  propulsive,   // free flight: vertical force, propulsive force, pitch and roll moments, inflow
  wind_tunnel,  // given shaft angle: a thrust target and zero first-harmonic flapping
  controls,     // given controls, inflow from momentum theory: only the response
};

// The helicopter of a propulsive trim, nondimensional: C_W = W / (rho pi R^2 (Omega R)^2),
// f / (pi R^2) the equivalent flat-plate area of the fuselage, offsets from the hub centre in R
// (x aft along the shaft-normal direction, z up along the shaft: docs/theory-forward-flight.md §5).
struct Helicopter {
  double weight_coefficient = 0.005;
  double flat_plate_area_ratio = 0.01;
  double x_cg = 0.0, z_cg = 0.0;      // X_FC, Z_FC: centre of gravity from the hub (z < 0: below)
  double x_drag = 0.0, z_drag = 0.0;  // X_FA, Z_FA: fuselage centre of drag from the hub
};

struct FlightCondition {
  double advance_ratio = 0.0;  // mu = V cos(alpha_R) / (Omega R)
  TrimKind trim = TrimKind::propulsive;
  Helicopter helicopter;
  // wind tunnel: shaft angle and thrust target (C_T / sigma)
  double shaft_angle = 0.0;    // rad
  double ct_over_sigma = 0.07;
  // controls given (TrimKind::controls): these, with the momentum inflow solved for
  Controls given;
};

}  // namespace rota::flight
