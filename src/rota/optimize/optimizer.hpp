#pragma once
// One interface for every optimization algorithm, chosen by name. Every algorithm is deterministic
// (no randomness, no threads): the same problem and options give the same sequence of designs,
// which is what makes the replay of an interrupted run (evaluation_log.hpp) exact.
#include <memory>
#include <string>
#include <vector>

#include "rota/optimize/problem.hpp"

namespace rota::optimize {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Exceptions thrown by Problem::evaluate propagate unchanged; a failed evaluation (ok == false)
  // does not throw, the algorithm steps back from it.
  virtual Result minimize(const Problem& problem, const Options& options) const = 0;
};

// std::invalid_argument for a name not in algorithm_names().
std::unique_ptr<Optimizer> make_optimizer(const std::string& name);
// "slsqp", "mma", "cobyla", "move-limits"
const std::vector<std::string>& algorithm_names();

// make_optimizer(options.algorithm)->minimize(problem, options)
Result minimize(const Problem& problem, const Options& options);

}  // namespace rota::optimize
