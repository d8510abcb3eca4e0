// The tableau holds y = x - lower >= 0 and one slack per row of A and per finite upper bound.
// Rows of A are normalized (largest coefficient 1) and the cost by its largest entry, so that one
// set of absolute tolerances serves problems in any units; rows whose right-hand side is negative
// at y = 0 get an artificial variable, which phase 1 drives to zero.
#include "rota/optimize/linear_program.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rota::optimize {

namespace {

constexpr double kPivotTol = 1e-11;    // smallest usable pivot (normalized rows)
constexpr double kCostTol = 1e-11;     // a reduced cost below -this improves (normalized cost)
constexpr double kFeasibleTol = 1e-9;  // phase-1 optimum above this * (1 + |rhs|): infeasible

class Tableau {
 public:
  Tableau(int rows, int cols) : T_(Eigen::MatrixXd::Zero(rows, cols + 1)), basis_(rows, -1), cols_(cols) {}

  double& at(int i, int j) { return T_(i, j); }
  double& rhs(int i) { return T_(i, cols_); }
  double rhs(int i) const { return T_(i, cols_); }
  double coefficient(int i, int j) const { return T_(i, j); }
  int rows() const { return int(T_.rows()); }
  int cols() const { return cols_; }
  int& basic(int i) { return basis_[std::size_t(i)]; }
  int basic(int i) const { return basis_[std::size_t(i)]; }
  int pivots() const { return pivots_; }

  // d_j = cost_j - sum_i cost_basic(i) T_ij
  double reduced_cost(const Eigen::VectorXd& cost, int j) const {
    double d = cost(j);
    for (int i = 0; i < rows(); ++i) d -= cost(basic(i)) * T_(i, j);
    return d;
  }
  double objective(const Eigen::VectorXd& cost) const {
    double f = 0;
    for (int i = 0; i < rows(); ++i) f += cost(basic(i)) * rhs(i);
    return f;
  }

  void pivot(int r, int j) {
    T_.row(r) /= T_(r, j);
    for (int i = 0; i < rows(); ++i) {
      const double f = T_(i, j);
      if (i != r && f != 0) T_.row(i) -= f * T_.row(r);
    }
    for (int i = 0; i < rows(); ++i) T_(i, cols_) = std::max(0.0, T_(i, cols_));  // round-off below 0
    T_(r, j) = 1;
    basis_[std::size_t(r)] = j;
    ++pivots_;
  }

  // Minimizes cost . (columns) over the columns j < allowed; Bland's rule: the lowest-index
  // improving column enters, the lowest-index basic variable among the tied ratios leaves.
  // Returns false when unbounded.
  bool simplex(const Eigen::VectorXd& cost, int allowed) {
    const int limit = 1000 + 50 * (rows() + cols());
    for (int iteration = 0; iteration < limit; ++iteration) {
      int enter = -1;
      for (int j = 0; j < allowed && enter < 0; ++j)
        if (!is_basic(j) && reduced_cost(cost, j) < -kCostTol) enter = j;
      if (enter < 0) return true;
      int leave = -1;
      double best = 0;
      for (int i = 0; i < rows(); ++i) {
        if (T_(i, enter) <= kPivotTol) continue;
        const double ratio = rhs(i) / T_(i, enter);
        const double tie = 1e-12 * (1 + std::abs(best));
        if (leave < 0 || ratio < best - tie || (ratio <= best + tie && basic(i) < basic(leave))) {
          leave = i;
          best = ratio;
        }
      }
      if (leave < 0) return false;
      pivot(leave, enter);
    }
    throw std::runtime_error("linear program: the simplex method did not terminate");
  }

  bool is_basic(int j) const {
    for (int b : basis_)
      if (b == j) return true;
    return false;
  }

 private:
  Eigen::MatrixXd T_;
  std::vector<int> basis_;
  int cols_;
  int pivots_ = 0;
};

}  // namespace

LpSolution solve_linear_program(const LinearProgram& lp) {
  const int n = int(lp.c.size()), m = int(lp.A.rows());
  if (lp.A.cols() != n || lp.b.size() != m || lp.lower.size() != n || lp.upper.size() != n)
    throw std::invalid_argument("linear program: inconsistent sizes");
  std::vector<int> bounded;  // variables with a finite upper bound: one row y_j <= upper - lower each
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(lp.lower(j)) || !(lp.lower(j) <= lp.upper(j)))
      throw std::invalid_argument("linear program: bad bounds on variable " + std::to_string(j));
    if (std::isfinite(lp.upper(j))) bounded.push_back(j);
  }
  const int R = m + int(bounded.size());

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(R, n);
  Eigen::VectorXd r(R), row_scale = Eigen::VectorXd::Ones(R);
  for (int i = 0; i < m; ++i) {
    M.row(i) = lp.A.row(i);
    r(i) = lp.b(i) - lp.A.row(i).dot(lp.lower);
    const double s = M.row(i).lpNorm<Eigen::Infinity>();
    if (s > 0) {
      row_scale(i) = s;
      M.row(i) /= s;
      r(i) /= s;
    }
  }
  for (std::size_t k = 0; k < bounded.size(); ++k) {
    const int j = bounded[k];
    M(m + int(k), j) = 1;
    r(m + int(k)) = lp.upper(j) - lp.lower(j);
  }
  const double cost_scale = lp.c.size() && lp.c.lpNorm<Eigen::Infinity>() > 0 ? lp.c.lpNorm<Eigen::Infinity>() : 1.0;

  int artificials = 0;
  for (int i = 0; i < R; ++i) artificials += r(i) < 0;
  const int slack0 = n, art0 = n + R, cols = n + R + artificials;
  Tableau t(R, cols);
  for (int i = 0, a = 0; i < R; ++i) {
    const double sign = r(i) < 0 ? -1.0 : 1.0;
    for (int j = 0; j < n; ++j) t.at(i, j) = sign * M(i, j);
    t.at(i, slack0 + i) = sign;
    t.rhs(i) = sign * r(i);
    if (sign < 0) {
      t.at(i, art0 + a) = 1;
      t.basic(i) = art0 + a++;
    } else {
      t.basic(i) = slack0 + i;
    }
  }

  LpSolution s;
  if (artificials > 0) {
    Eigen::VectorXd phase1 = Eigen::VectorXd::Zero(cols);
    phase1.tail(artificials).setOnes();
    t.simplex(phase1, cols);  // bounded below by 0
    if (t.objective(phase1) > kFeasibleTol * (1 + r.lpNorm<Eigen::Infinity>())) {
      s.status = LpSolution::Status::infeasible;
      s.pivots = t.pivots();
      return s;
    }
    // artificials left in the basis at zero: pivot them out, or leave them on a redundant row
    for (int i = 0; i < R; ++i) {
      if (t.basic(i) < art0) continue;
      for (int j = 0; j < art0; ++j)
        if (!t.is_basic(j) && std::abs(t.coefficient(i, j)) > kPivotTol) {
          t.pivot(i, j);
          break;
        }
    }
  }
  Eigen::VectorXd phase2 = Eigen::VectorXd::Zero(cols);
  phase2.head(n) = lp.c / cost_scale;
  if (!t.simplex(phase2, art0)) {
    s.status = LpSolution::Status::unbounded;
    s.pivots = t.pivots();
    return s;
  }

  s.status = LpSolution::Status::optimal;
  s.pivots = t.pivots();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < R; ++i)
    if (t.basic(i) < n) y(t.basic(i)) = t.rhs(i);
  s.x = (lp.lower + y).cwiseMin(lp.upper);
  s.objective = lp.c.dot(s.x);
  // the multiplier of a row is the reduced cost of its slack (whatever the row's sign in the tableau)
  s.multipliers.resize(m);
  for (int i = 0; i < m; ++i)
    s.multipliers(i) = std::max(0.0, t.reduced_cost(phase2, slack0 + i)) * cost_scale / row_scale(i);
  return s;
}

}  // namespace rota::optimize
