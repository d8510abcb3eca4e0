#pragma once
// Hover (docs/theory-hover.md §4-5, step 1): the nonlinear aeroelastic static equilibrium of the blade with
// its airloads in the same residual, the uniform inflow from momentum theory solved together
// with it, and optionally the collective as a further unknown trimmed to a thrust coefficient.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rota/hover/rotor_parameters.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::hover {

enum class InflowModel {
  momentum,    // uniform, lambda = sqrt(C_T / 2), solved with the equilibrium
  prescribed,  // uniform, given
  linear,      // Drees-type first harmonic; in hover identical to `momentum`
};

// A converged neighbour to start from (continuation along a sweep): its dofs, inflow and
// collective. The static pre-solve starts from its deflections, at its inflow moved by the
// rigid-blade change between the collectives.
struct HoverStart {
  Eigen::VectorXd q;
  double inflow = 0.0;
  double collective_deg = 0.0;  // used as the start when the collective is trimmed
};

struct HoverOptions {
  std::optional<double> collective_deg;  // given collective (root pitch, degrees), or
  std::optional<double> ct_over_sigma;   // the collective trimmed to this C_T / sigma, or
  std::optional<double> thrust_coefficient;  // to this C_T
  InflowModel inflow = InflowModel::momentum;
  double prescribed_inflow = 0.0;        // lambda, for InflowModel::prescribed
  // the first solve at the starting inflow and collective: loose, the coupled Newton finishes it
  structure::StaticOptions static_options{60, 1e-3, 64, {}, {}};
  int max_iterations = 40;               // coupled Newton iterations
  double tolerance = 1e-9;               // |R| relative to the load scale; C_T to 1e-12
  std::optional<HoverStart> start;       // none: from the undeformed blade, through the static pre-solve
  // Called after each Newton iteration (the static pre-solve's too) with a line for a log.
  std::function<void(const std::string&)> progress;
};

struct HoverResult {
  structure::StaticResult equilibrium;
  std::optional<beam::BladeModel> model;  // at the final collective and inflow (for the stability)
  double collective_deg = 0.0;
  double inflow = 0.0;                    // lambda
  double thrust_coefficient = 0.0, ct_over_sigma = 0.0, torque_coefficient = 0.0;
  double max_angle_of_attack_deg = 0.0;   // over the span: the linear lift knows no stall
  RotorParameters rotor;
  int coupled_iterations = 0;
  numerics::Convergence convergence;                // of the coupled Newton iteration (its governing equation)
};

// Throws rota::ConvergenceError when no equilibrium is found, InputError-free (the case is valid).
HoverResult solve_hover(const beam::StructuralCase& c, const HoverOptions& options);

// The starting collective (degrees) for a thrust target from rigid-blade blade-element theory:
// C_T / sigma = (a / 2)(theta_75 / 3 - lambda / 2) with the pitch at 0.75 R.
double rigid_blade_collective_deg(const beam::StructuralCase& c, double ct_over_sigma, double solidity);

}  // namespace rota::hover
