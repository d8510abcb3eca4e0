#pragma once
// The nondimensional rotor parameters of the literature (docs/theory-hover.md §3) from the
// dimensional blade: solidity, Lock number, chord/radius, and the thrust and torque coefficients
// of given hub loads.
#include "rota/beam/blade_model.hpp"

namespace rota::hover {

struct RotorParameters {
  double solidity = 0.0;        // sigma = N_b c / (pi R)
  double lock_number = 0.0;     // gamma = rho a c R^4 / I_b
  double chord_over_radius = 0.0;
  double flap_inertia = 0.0;    // I_b = int m r^2 dr over the beam (r from the rotor axis)
  double disk_area = 0.0;       // pi R^2
};

// Needs a case with aerodynamics (aero.enabled); the mass is that of the structural model.
RotorParameters rotor_parameters(const beam::BladeModel& model);

// C_T = N_b F_z / (rho pi R^2 (Omega R)^2) and C_Q = -N_b M_z / (rho pi R^2 (Omega R)^2 R): the
// shaft torque that drives the rotor against the airloads of one blade (F_z, M_z at the hub).
struct RotorCoefficients {
  double thrust = 0.0, torque = 0.0;
};
RotorCoefficients rotor_coefficients(const beam::BladeModel& model, const beam::AirloadResultant& loads);
// The factor that turns one blade's vertical hub force into C_T.
double thrust_coefficient_per_force(const beam::BladeModel& model);

}  // namespace rota::hover
