#pragma once
// Nonlinear static equilibrium of the rotating blade under centrifugal and applied loads:
// Newton with a backtracking line search, and load stepping when a full step fails.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "rota/beam/blade_model.hpp"
#include "rota/numerics/convergence.hpp"

namespace rota::structure {

struct StaticOptions {
  int max_iterations = 60;      // Newton iterations per load step
  double tolerance = 1e-9;      // on |R| relative to the reference force scale
  int max_load_steps = 64;      // the load may be split down to 1/64
  // A start (a neighbouring equilibrium, for continuation): Newton from it at the full load; when
  // that fails, from the undeformed blade with load steps. Empty: from the undeformed blade.
  Eigen::VectorXd start;
  // Called after each Newton iteration with a line for a log (a long solve of a large mesh).
  std::function<void(const std::string&)> progress;
};

struct StaticResult {
  Eigen::VectorXd q;                        // global dofs at equilibrium
  std::vector<beam::NodeDeflection> stations;  // every node, root to tip
  beam::NodeDeflection tip;
  int iterations = 0;                       // Newton iterations, all load steps
  int load_steps = 1;
  double residual_norm = 0.0;               // |R| at the solution (force units)
  std::vector<double> residual_history;     // |R| after each iteration
  numerics::Convergence convergence;                  // how the full-load solution was accepted (|R| / force scale)
};

// Throws rota::ConvergenceError (with a summary of the residuals) when no equilibrium is found.
StaticResult solve_static(const beam::BladeModel& model, const StaticOptions& options = {});

}  // namespace rota::structure
