#pragma once
// Derivatives of the forward-flight solution with respect to design parameters
// (docs/theory-sensitivities.md): the trim controls, C_T, the tip flapping, the N_b/rev hub loads
// and the vibration objective, for the structural optimization.
//
// The direct (implicit-function) method: at the converged solution x = (Y, trim unknowns) of the
// coupled equations F(x, p) = 0 (CoupledEquations), dx/dp = -J^-1 dF/dp with J = dF/dx computed
// once; dF/dp by central differences of the residual alone (the blade rebuilt from the perturbed
// design on the baseline's modal basis); then the outputs' total derivatives by central
// differences along (p +- h, x +- h dx/dp). No re-solve: per parameter two design builds and four
// balance evaluations, whatever the number of outputs.
//
// The modal basis (q_ref and the mode shapes): solve_forward_flight builds it from each design, so
// the default rebuilds it at p +- h too (the mode signs aligned with the baseline's), which makes
// the derivatives those of the functions an optimizer computes. Holding the baseline's basis
// fixed instead (direct_fixed_basis) is cheaper but differs by the basis's truncation: up to 20 %
// on a uniform blade, factors on a composite one (measured in docs/theory-sensitivities.md). The finite-difference methods re-solve the neighbouring
// designs, warm-started from the baseline, on the fixed basis (the direct method's exact
// counterpart) or on a rebuilt one (the optimizer's functions): for checking.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rota/flight/forward_flight.hpp"

namespace rota::flight {

// What the blade and the flight are at one value of a parameter.
struct DesignPoint {
  beam::StructuralCase structure;  // with aerodynamics (input::aeroelastic_case)
  FlightCondition flight;
};
using DesignFamily = std::function<DesignPoint(double value)>;

struct DesignParameter {
  std::string name;   // e.g. its case-file path
  double value = 0.0; // at the baseline
  DesignFamily at;
  // The difference step h: 0 picks kRelativeStep |value|, or kRelativeStep zero_scale where the
  // value is 0 (the CLI gives degree parameters a zero_scale of 10: h = 1e-3 deg).
  double step = 0.0;
  double zero_scale = 1.0;
};
constexpr double kRelativeStep = 1e-4;
double difference_step(const DesignParameter& p);

// The finite-difference stencil of a parameter: central where p +- h are both designs of the
// case, else the second-order one-sided one on the side that is (a value at a bound of the
// schema, e.g. a drag coefficient of 0); the derivative is sum_i weights_i f(p + offsets_i h) / h.
// Throws std::invalid_argument when neither side fits.
struct DifferenceStencil {
  std::string kind;    // "central", "forward" or "backward"
  std::string reason;  // one-sided: the perturbation that left the domain, and the case's message
  std::vector<double> offsets, weights;
};
DifferenceStencil difference_stencil(const DesignParameter& p, double h);

// The outputs differentiated (and their values at the baseline).
struct FlightOutputs {
  Controls controls;         // rad (inflow ratio)
  double thrust_coefficient = 0.0;  // C_T
  double flap_1c = 0.0, flap_1s = 0.0;  // tip flapping harmonics / (R - e)
  Load6 hub_cos = Load6::Zero(), hub_sin = Load6::Zero();  // N_b/rev, / (m0 Omega^2 R^2 [R])
  double objective = 0.0;           // vibration_objective

  static constexpr int kSize = 5 + 3 + 12 + 1;
  // collective, cyclic_cos, cyclic_sin, shaft_angle, inflow, thrust_coefficient, flap_1c, flap_1s,
  // Fx_cos, Fx_sin, ..., Mz_cos, Mz_sin, objective
  static const std::vector<std::string>& names();
  Eigen::VectorXd vector() const;
  static FlightOutputs from_vector(const Eigen::VectorXd& v);
};
FlightOutputs flight_outputs(const ForwardFlightResult& r);

enum class SensitivityMethod {
  direct,              // implicit function, the basis rebuilt at p +- h (its modes sign-aligned with the
                       // baseline's): the derivative of solve_forward_flight's own functions (the default)
  direct_fixed_basis,  // implicit function, the baseline's basis held fixed (cheaper, an approximation)
  fixed_basis_fd,      // central differences of re-solves on the baseline's basis
  rebuilt_basis_fd,    // central differences of complete re-solves (basis rebuilt: the optimizer's functions)
};
// "direct", "direct-fixed-basis", "fixed-basis-fd", "rebuilt-basis-fd"; std::invalid_argument otherwise
SensitivityMethod sensitivity_method(const std::string& name);
std::string sensitivity_method_name(SensitivityMethod m);

struct SensitivityOptions {
  SensitivityMethod method = SensitivityMethod::direct;
  // The options of the baseline's solution (basis, harmonics): the re-solves of the
  // finite-difference methods use them, with the tolerance below.
  ForwardFlightOptions flight;
  double resolve_tolerance = 1e-12;
  // The finite-difference methods' step: this times difference_step (their re-solves converge to
  // a tolerance, not to round-off: a larger step keeps that error small against the change).
  double resolve_step_factor = 10.0;
  std::function<void(const std::string&)> progress;  // one line per parameter
  // Further outputs of a solution (e.g. Floquet exponents, another hub-load harmonic), computed
  // from the result filled at every state the method visits and differentiated with the others.
  std::function<Eigen::VectorXd(const ForwardFlightResult&)> extra_outputs;
  bool extra_at_baseline = true;  // false: FlightSensitivity::extra_baseline left empty (the caller has it)
  // Parameters differentiated at once (each on its own thread, its own blades): the results do
  // not depend on the count.
  int threads = 1;
};

struct ParameterSensitivity {
  std::string name;
  double value = 0.0, step = 0.0;
  FlightOutputs derivative;  // d output / d parameter, per unit of the parameter
  Eigen::VectorXd extra;     // d extra_outputs / d parameter (empty without extra_outputs)
  double seconds = 0.0;      // wall time of this parameter
  std::string difference = "central";  // DifferenceStencil::kind
  std::string difference_reason;       // why one-sided
  // finite-difference methods: the re-solve of the two that is further from its tolerance
  std::optional<numerics::Convergence> convergence;
};

struct FlightSensitivity {
  SensitivityMethod method = SensitivityMethod::direct;
  FlightOutputs baseline;
  Eigen::VectorXd extra_baseline;  // extra_outputs of the baseline (empty without them)
  numerics::Convergence convergence;  // the baseline solution's
  std::vector<ParameterSensitivity> parameters;
  double setup_seconds = 0.0;  // direct: the Jacobian and its factors
  double seconds = 0.0;        // all of it
};

// The derivatives at a converged baseline solution of the design at the parameters' values
// (every family's at(value) must give that design). Throws ConvergenceError when a re-solve
// (finite-difference methods) fails, and whatever the families throw.
FlightSensitivity flight_sensitivities(const ForwardFlightResult& baseline, const std::vector<DesignParameter>& params,
                                       const SensitivityOptions& o = {});

}  // namespace rota::flight
