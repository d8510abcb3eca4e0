#include "rota/optimize/problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rota::optimize {

double max_constraint(const Evaluation& e) {
  return e.constraints.size() ? e.constraints.maxCoeff() : -std::numeric_limits<double>::infinity();
}

bool is_feasible(const Evaluation& e, double constraint_tolerance) {
  return e.ok && max_constraint(e) <= constraint_tolerance;
}

void validate(const Problem& p, const Options& o) {
  const auto n = p.initial.size();
  auto fail = [](const std::string& what) { throw std::invalid_argument("optimization problem: " + what); };
  if (n == 0) fail("no design variables");
  if (p.lower.size() != n || p.upper.size() != n) fail("the bounds and the initial design differ in size");
  if (p.scale.size() != 0 && p.scale.size() != n) fail("the scale and the initial design differ in size");
  if (p.constraint_count < 0) fail("negative constraint count");
  if (!p.evaluate) fail("no evaluate function");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(p.initial(i))) fail("initial design variable " + std::to_string(i) + " is not finite");
    if (!(p.lower(i) <= p.initial(i) && p.initial(i) <= p.upper(i)))
      fail("initial design variable " + std::to_string(i) + " is outside its bounds");
    if (p.scale.size() && !(p.scale(i) > 0 && std::isfinite(p.scale(i))))
      fail("scale of design variable " + std::to_string(i) + " is not positive and finite");
  }
  if (o.max_iterations < 1) fail("max_iterations must be at least 1");
  if (!(o.tolerance > 0)) fail("tolerance must be positive");
  if (!(o.constraint_tolerance >= 0)) fail("constraint_tolerance must not be negative");
  if (!(o.move_limit > 0) || !(o.move_floor > 0)) fail("move_limit and move_floor must be positive");
  if (!(o.move_limit_min > 0 && o.move_limit_min < 1)) fail("move_limit_min must be in (0, 1)");
}

}  // namespace rota::optimize
