#pragma once
// The optimization problem as every algorithm sees it: bounded design variables, one objective and
// inequality constraints g(x) <= 0, all computed by one call (one analysis of the design). Nothing
// here knows what the functions are: the structural optimization builds a Problem from a rotor case.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace rota::optimize {

// One evaluation of the functions at a design x (in the user's units).
struct Evaluation {
  bool ok = true;        // false: the analysis failed at this design (no trim, divergence)
  std::string failure;   // why, when !ok
  double objective = 0;
  Eigen::VectorXd constraints;  // g_i(x) <= 0 is feasible, size m
  bool has_gradient = false;
  Eigen::VectorXd objective_gradient;   // size n
  Eigen::MatrixXd constraint_jacobian;  // m x n
};

struct Problem {
  Eigen::VectorXd lower, upper, initial;  // size n; initial inside the bounds (bounds may be infinite)
  // size n, > 0, the typical size of each variable (empty: all 1). The optimizers work on
  // (x - initial) / scale, so that tolerances and penalties mean the same for every variable.
  Eigen::VectorXd scale;
  int constraint_count = 0;  // m
  // need_gradient false: the algorithm does not use derivatives there (COBYLA, some line-search
  // points of SLSQP); the caller may skip them. When true, an ok evaluation must have them.
  // Constraints of different kinds should be normalized (e.g. value / limit - 1): the merit
  // functions and the constraint tolerance compare them with each other.
  std::function<Evaluation(const Eigen::VectorXd& x, bool need_gradient)> evaluate;
};

// What one iteration did (see Options::max_iterations for what an iteration is).
struct Iteration {
  int iteration = 0;     // 1, 2, ...
  Eigen::VectorXd x;     // the design evaluated in this iteration (the trial)
  double objective = 0;  // there; NaN when the analysis failed
  double max_constraint = 0;  // largest g_i there (-inf without constraints); NaN when it failed
  double step = 0;       // largest |dx_i| / scale_i from the previous design (evaluated or current)
  int evaluations = 0;   // calls of Problem::evaluate so far
  bool failed_trial = false;  // the analysis failed at x
  // move-limits: x became the current design. NLopt does not tell which of its evaluations it
  // accepts: there, true unless the analysis failed.
  bool accepted = true;
  std::string note;      // why a trial was rejected or failed, the move limit, ...
};

struct Options {
  std::string algorithm = "slsqp";  // one of algorithm_names(): slsqp | mma | cobyla | move-limits
  // slsqp, mma: an iteration is one evaluation (NLopt does not expose its major iterations), so
  // this is NLopt's maxeval. cobyla: maxeval = max_iterations * (n + 1), an iteration being one
  // evaluation too (COBYLA needs n + 1 of them for one linear model). move-limits: the number of
  // linear subproblems solved, accepted or rejected.
  int max_iterations = 40;
  // The relative change of the objective that stops it (move-limits: over an accepted step to a
  // feasible design); for NLopt also a change of x below this in units of `scale`.
  double tolerance = 1e-4;
  double constraint_tolerance = 1e-6;  // g_i <= this counts as feasible
  double move_limit = 0.2;  // move-limits: fraction of |x_i| ...
  double move_floor = 2.0;  // ... with this absolute floor (> 0, user units, e.g. degrees, for variables at 0)
  double move_limit_min = 1e-4;  // move-limits: stop when the limits shrank below this fraction of their start
  // Called after every iteration; return false to stop (an interrupt): Result::reason "interrupted".
  std::function<bool(const Iteration&)> on_iteration;
};

struct Result {
  Eigen::VectorXd x;       // the best design seen: feasible with the lowest objective, else the least infeasible
  Evaluation at_optimum;   // its evaluation (without gradient if the algorithm did not ask for it there)
  bool converged = false;  // stopped by a convergence test at a feasible design
  std::string reason;      // "objective change below tolerance", "iteration limit reached", "interrupted", ...
  int iterations = 0;
  int evaluations = 0;     // calls of Problem::evaluate
  std::vector<Iteration> history;
};

// The largest g_i of an evaluation (-infinity without constraints).
double max_constraint(const Evaluation& e);
// ok, and max_constraint <= tolerance.
bool is_feasible(const Evaluation& e, double constraint_tolerance);
// std::invalid_argument when the sizes, bounds, scale or options are inconsistent.
void validate(const Problem& problem, const Options& options);

}  // namespace rota::optimize
