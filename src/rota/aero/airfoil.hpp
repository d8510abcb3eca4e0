#pragma once
// The aerodynamic description of the blade (docs/theory-hover.md §1): one airfoil along the span, the air
// density, and how reverse flow is detected. Inputs only; the strip theory is strip_theory.hpp.
#include <cmath>

namespace rota::aero {

// A typical rotor airfoil's stall onset at low Mach (deg): the linear lift knows no stall, so
// beyond it lift and damping are overestimated (a warning, not an error).
inline constexpr double kStallWarningDeg = 12.0;

struct Airfoil {
  double semichord = 0.0;           // b = c / 2 [L]
  double lift_slope = 2.0 * M_PI;   // a, per radian
  double drag_coefficient = 0.01;   // C_d0, profile drag
  double moment_coefficient = 0.0;  // C_m0, about the aerodynamic centre, nose up
  double ac_offset = 0.0;           // x_A: aerodynamic centre ahead of the elastic axis [L]
};

// Reverse flow (docs/theory-hover.md §1): where the air meets the trailing edge first, lift and moment
// vanish and the drag still opposes the blade's motion relative to the air.
enum class ReverseFlow {
  pointwise,  // at every Gauss point where the chordwise velocity U_eta' < 0 (implicit)
  circle,     // inside the classical circle r/R + mu sin(psi) < 0 (known a priori)
  none,       // no special treatment: the attached-flow lift continued into the region as the
              // classical closed-form (linear, rigid-blade) theory integrates it; comparisons only
};

struct AeroInput {
  bool enabled = false;
  double air_density = 0.0;  // rho_A [M/L^3]
  Airfoil airfoil;
  ReverseFlow reverse_flow = ReverseFlow::pointwise;
  bool apparent_mass = true;  // non-circulatory lift and moment (Greenberg); off: circulatory only
};

// The air the rotor moves through, nondimensional by Omega R (docs/theory-hover.md §1-2), in the rotating
// hub frame: V_A = Omega R (mu cos psi, -mu sin psi, -lambda(r, psi)), with the linear inflow
// lambda = lambda0 (1 + kx r/R cos psi + ky r/R sin psi) (kx = ky = 0: uniform).
struct Inflow {
  double advance_ratio = 0.0;  // mu
  double inflow_ratio = 0.0;   // lambda0, positive down through the disk
  double kx = 0.0, ky = 0.0;   // linear (Drees-type) inflow gradients
  double azimuth = 0.0;        // psi of the blade, rad (0: over the tail)
};

}  // namespace rota::aero
