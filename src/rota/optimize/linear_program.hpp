#pragma once
// A small dense linear program, solved exactly (to round-off, at a vertex, in a finite number of
// pivots) by the two-phase simplex method with Bland's rule. It is the subproblem of the
// move-limits algorithm: at most some ten variables and a few tens of constraints, for which a
// dense tableau is the simplest well-defined method, and Bland's rule cannot cycle on the
// degenerate vertices that move limits and active bounds make common.
#include <Eigen/Dense>

namespace rota::optimize {

// minimize c . x  subject to  A x <= b,  lower <= x <= upper  (lower finite, upper may be +infinity)
struct LinearProgram {
  Eigen::VectorXd c;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd lower, upper;
};

struct LpSolution {
  enum class Status { optimal, infeasible, unbounded };
  Status status = Status::infeasible;
  Eigen::VectorXd x;            // when optimal: a vertex solution
  double objective = 0;         // c . x
  Eigen::VectorXd multipliers;  // when optimal: of the rows of A, >= 0 (d objective / d b_i = -multiplier_i)
  int pivots = 0;
};

// std::invalid_argument for inconsistent sizes, an infinite lower bound or lower > upper.
LpSolution solve_linear_program(const LinearProgram& lp);

}  // namespace rota::optimize
