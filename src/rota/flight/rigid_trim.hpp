#pragma once
// The rigid-blade trim that starts the coupled solution (docs/theory-forward-flight.md §6): blade-element theory of a
// centrally hinged rigid blade with linear twist and uniform momentum inflow (Johnson, Helicopter
// Theory, 5.x), controls for a tip-path plane normal to the shaft. Starting values only: the
// coupled Newton iteration finishes the trim of the elastic blade.
#include "rota/beam/blade_input.hpp"
#include "rota/flight/flight.hpp"

namespace rota::flight {

struct RigidTrimInputs {
  double lift_slope = 2.0 * M_PI;
  double solidity = 0.07;
  double lock_number = 5.5;
  double twist = 0.0;          // theta_tw, linear twist per radius (rad), tip minus hub
  double pitch_offset = 0.0;   // hub pitch of the twist line minus the root pitch (rad)
};

Controls rigid_trim(const FlightCondition& fc, const RigidTrimInputs& in);

// C_T / sigma of the rigid blade by blade-element theory (closed_form.md), with theta_0 the pitch
// at the rotor axis: (a/2)[(theta_0/3)(1 + 3/2 mu^2) + (theta_tw/4)(1 + mu^2) + (mu/2) theta_1s - lambda/2].
double blade_element_ct_over_sigma(double lift_slope, double mu, double theta0, double twist, double theta1s,
                                   double lambda);

}  // namespace rota::flight
