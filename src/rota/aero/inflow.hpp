#pragma once
// Rotor inflow from momentum theory (docs/theory-hover.md §2) and the linear (Drees) inflow gradients.
namespace rota::aero {

// Uniform momentum inflow lambda = mu tan(alpha) + C_T / (2 sqrt(mu^2 + lambda^2)), by Newton
// from the hover value; signed so that a negative thrust gives an upward inflow.
double momentum_inflow(double thrust_coefficient, double advance_ratio = 0.0, double tan_alpha = 0.0);

// Drees' first-harmonic inflow gradients kx, ky (Johnson, Helicopter Theory 4.1.5) for advance
// ratio mu and inflow lambda: wake skew chi = atan(mu / lambda). Hover: kx = ky = 0.
struct InflowGradients {
  double kx = 0.0, ky = 0.0;
};
InflowGradients drees_gradients(double advance_ratio, double inflow_ratio);

}  // namespace rota::aero
