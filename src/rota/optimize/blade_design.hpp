#pragma once
// The blade-design problem of the structural optimization (docs/theory-optimization.md): design
// variables that are numbers of the case (ply angles, tip sweep, tip anhedral, ...), the vibratory
// hub-load objective over one or more flight conditions, and the frequency and aeroelastic
// stability constraints, each written g <= 0.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rota/flight/flight_sensitivity.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/hover/aeroelastic_stability.hpp"
#include "rota/hover/hover_equilibrium.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::optimize {

struct DesignVariable {
  std::string name;  // as the user calls it (lambda_h, sweep, ...)
  std::string path;  // the case number(s) it sets (input/case_edit.hpp)
  double lower = 0.0, upper = 0.0, initial = 0.0;
  double scale = 1.0;  // the optimizer's unit of this variable (> 0)
};

// The hub-load measure of the objective, on the nondimensional amplitudes A of one harmonic.
enum class HubLoadNorm {
  j1,        // |(A_Fx, A_Fy, A_Fz)|: the hub shears
  j2,        // |(A_Fx, A_Fy, A_Fz)| + |(A_Mx, A_My, A_Mz)|: shears and moments
  weighted,  // sum w_k A_k^2 (smooth where a load passes through zero)
};

struct VibrationObjective {
  HubLoadNorm norm = HubLoadNorm::j1;
  std::array<double, 6> weights{1, 1, 1, 0, 0, 0};  // HubLoadNorm::weighted: Fx, Fy, Fz, Mx, My, Mz
  int harmonic = 0;                                  // of the rotor revolution; 0: the blade count
};

// One flight condition of a multi-point objective.
struct FlightPoint {
  flight::FlightCondition flight;
  double weight = 1.0;
};

// A rotating in-vacuo frequency kept in a band; the mode is followed from design to design by
// its shape (the largest MAC with the baseline design's mode of that label), not by its label.
struct FrequencyConstraint {
  std::string mode;  // label at the baseline design: 1L, 1F, 2F, 1T, ...
  std::optional<double> lower_per_rev, upper_per_rev;
};

struct StabilityConstraint {
  double max_real_per_rev = 0.0;  // every retained mode's Re s / Omega below this
};

struct HoverStabilityConstraint {
  double ct_over_sigma = 0.0;     // the hover condition (the collective trimmed to it)
  double max_real_per_rev = 0.0;
};

struct DesignConstraints {
  std::vector<FrequencyConstraint> frequencies;
  std::optional<StabilityConstraint> floquet;  // at every flight condition
  std::optional<HoverStabilityConstraint> hover;
};

// The analyses' settings, from the case.
struct AnalysisSettings {
  flight::ForwardFlightOptions flight;
  flight::FloquetOptions floquet;
  structure::ModesOptions modes;
  hover::HoverOptions hover;
  hover::StabilityOptions stability;
};

// The optimizer and its settings (optimize/optimizer.hpp runs them).
struct OptimizerSettings {
  std::string algorithm = "slsqp";  // slsqp | mma | cobyla | move-limits
  int max_iterations = 40;
  double tolerance = 1e-4;
  double move_limit = 0.2, move_floor = 2.0;  // move-limits
};

struct BladeDesignProblem {
  std::vector<DesignVariable> variables;
  VibrationObjective objective;
  std::vector<FlightPoint> conditions;  // at least one
  DesignConstraints constraints;
  AnalysisSettings settings;
  OptimizerSettings optimizer;
  // Kreisselmeier-Steinhauser envelope of the stability real parts (per rev): it exceeds the
  // largest by at most ln(modes) / rho, and is smooth where the least-damped mode changes.
  double ks_rho = 200.0;
};

// The blade and flight of the design x (values of the variables, in their order); the flight is
// the case's (the conditions replace it).
using DesignBuilder = std::function<flight::DesignPoint(const Eigen::VectorXd& x)>;

}  // namespace rota::optimize
