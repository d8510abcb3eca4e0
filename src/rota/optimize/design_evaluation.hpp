#pragma once
// One design of the blade-design problem analysed: the trimmed forward flight at every condition
// (its N_b/rev hub loads, the objective), the rotating frequencies in vacuo, the Floquet and hover
// stability, each constraint g <= 0, and on request their gradients with respect to every design
// variable (docs/theory-optimization.md, "Gradients"):
//   - hub loads and Floquet envelope: the implicit-function sensitivities of the trimmed solution
//     (flight/flight_sensitivity.hpp, the modal basis rebuilt with the design), the Floquet
//     exponents computed along the same tangent (p +- h, x(p) +- h dx/dp): no re-trim;
//   - frequencies and hover stability: central differences of complete re-analyses (sections
//     re-analysed, equilibrium re-solved); each costs a few tens of milliseconds.
// The variables' pieces run on `threads` threads; the results do not depend on the count.
#include <Eigen/Dense>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rota/optimize/blade_design.hpp"

namespace rota::optimize {

// A constraint at one design: the constrained quantity, its limit, and g (normalized, <= 0
// feasible): frequencies 1 - f / f_lower and f / f_upper - 1; stability (envelope - limit) /
// kStabilityScale.
struct ConstraintValue {
  std::string name;
  double value = 0.0, limit = 0.0, g = 0.0;
  bool satisfied = false;  // g <= kFeasibility
};
constexpr double kStabilityScale = 0.01;  // per rev: g = 1 is 0.01/rev beyond the limit
constexpr double kFeasibility = 1e-6;     // a g this small counts as met (the optimizers' tolerance)

struct ConditionResult {
  double weight = 1.0;
  double advance_ratio = 0.0;
  flight::Controls controls;
  flight::Load6 cosine = flight::Load6::Zero(), sine = flight::Load6::Zero();  // the harmonic, nondimensional
  flight::Load6 amplitude() const { return (cosine.array().square() + sine.array().square()).sqrt(); }
  double measure = 0.0;  // the objective's hub-load measure here
  // Floquet (with a floquet constraint): the envelope and the least-damped exponent
  std::optional<double> envelope, least_damped_real;
  std::string least_damped_label;
};

struct TrackedFrequency {
  std::string mode;   // the label at the baseline
  std::string label;  // the label of the mode followed, at this design
  double per_rev = 0.0;
  double mac = 1.0;   // with the baseline's mode
};

struct DesignReport {
  Eigen::VectorXd x;
  bool ok = false;
  std::string failure;  // why not, when !ok
  double objective = 0.0;
  std::vector<ConditionResult> conditions;
  std::vector<TrackedFrequency> frequencies;  // one per frequency constraint
  std::optional<double> hover_envelope, hover_least_damped;
  std::vector<ConstraintValue> constraints;
  bool has_gradient = false;
  Eigen::VectorXd objective_gradient;   // per unit of each variable
  Eigen::MatrixXd constraint_jacobian;  // constraints x variables
  double analysis_seconds = 0.0, sensitivity_seconds = 0.0, frequency_seconds = 0.0, hover_seconds = 0.0;

  bool feasible() const;
  double max_constraint() const;  // -inf without constraints
};

// A frequency constraint names a mode the baseline design does not have.
struct UnknownModeError : std::invalid_argument {
  UnknownModeError(int constraint, const std::string& what) : std::invalid_argument(what), constraint(constraint) {}
  int constraint;  // index in DesignConstraints::frequencies
};

class DesignEvaluator {
 public:
  // Analyses the baseline design (the variables' initial values): the reference of the objective
  // and of the followed modes. Throws ConvergenceError when the baseline cannot be analysed,
  // UnknownModeError for a frequency constraint's unknown mode, std::invalid_argument when the
  // objective's harmonic is not resolved by the solution's azimuths.
  DesignEvaluator(BladeDesignProblem problem, DesignBuilder builder, int threads = 1);

  // The design x analysed; a design whose analysis fails (no trim, a diverged equilibrium) comes
  // back with ok = false and the reason, never as an exception.
  DesignReport evaluate(const Eigen::VectorXd& x, bool gradient) const;

  const DesignReport& baseline() const { return baseline_; }
  const BladeDesignProblem& problem() const { return problem_; }
  int constraint_count() const { return int(constraint_names_.size()); }
  const std::vector<std::string>& constraint_names() const { return constraint_names_; }

 private:
  // The analyses of the last design evaluated: an optimizer often asks for the gradient at the
  // design it has just evaluated (a line search's accepted point), which then needs no new trim.
  struct SolvedCondition {
    std::shared_ptr<const flight::ForwardFlightResult> flight;
    Eigen::VectorXd extras;  // the hub-load harmonic and the Floquet envelope (flight_extras)
    int floquet_steps = 0;
    bool floquet_magnus = false;  // the integrator the design's Floquet took (the neighbours take it too)
    double least_damped_real = 0.0;
    std::string least_damped_label;
  };
  struct Solved {
    Eigen::VectorXd x;
    std::vector<SolvedCondition> conditions;
    std::vector<TrackedFrequency> frequencies;
    std::optional<double> hover_envelope, hover_least_damped;
  };
  DesignReport analyse(const Eigen::VectorXd& x, bool gradient) const;

  BladeDesignProblem problem_;
  DesignBuilder builder_;
  int threads_ = 1;
  std::vector<double> measure0_;               // the baseline's measure per condition
  std::vector<Eigen::VectorXd> mode_shapes0_;  // of each frequency constraint's mode
  int harmonic_ = 0;
  double hover_band_ = 0.0;  // per rev: hover eigenvalues above it are not the retained modes
  std::vector<std::string> constraint_names_;
  DesignReport baseline_;
  mutable std::mutex cache_mutex_;
  mutable std::shared_ptr<const Solved> last_;
};

}  // namespace rota::optimize
