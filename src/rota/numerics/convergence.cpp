#include "rota/numerics/convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rota::numerics {

double roundoff_floor(double term_scale) {
  return kFloorSafety * std::numeric_limits<double>::epsilon() * std::abs(term_scale);
}

Eigen::VectorXd product_terms(const Eigen::MatrixXd& K, const Eigen::VectorXd& q) {
  return (K.cwiseAbs2() * q.cwiseAbs2()).cwiseSqrt();
}

std::string accepted_by_name(Convergence::AcceptedBy a) {
  return a == Convergence::AcceptedBy::floor ? "floor" : "tolerance";
}

bool ConvergenceTest::check(const std::vector<ResidualPart>& parts, int iterations, bool stalled) {
  bool below_tolerance = true;
  within_ = true;
  double measure = 0.0;
  const ResidualPart* governing = parts.empty() ? nullptr : &parts.front();
  for (const ResidualPart& p : parts) {
    const bool tol = p.residual <= p.tolerance;  // false for NaN
    const bool floor = p.residual <= kFloorBand * p.floor;
    below_tolerance = below_tolerance && tol;
    within_ = within_ && (tol || floor);
    const double m = p.residual / std::max({p.tolerance, p.floor, std::numeric_limits<double>::min()});
    if (!(m <= measure)) measure = m, governing = &p;  // NaN governs
  }
  const bool falling_slowly = previous_measure_ >= 0.0 && !(measure < kStallRatio * previous_measure_);
  previous_measure_ = measure;
  if (governing) {
    result_.residual = governing->residual;
    result_.floor = governing->floor;
    result_.tolerance = governing->tolerance;
    history_.push_back(governing->residual);
  }
  result_.iterations = iterations;
  if (below_tolerance) {
    result_.accepted_by = Convergence::AcceptedBy::tolerance;
    return true;
  }
  if (within_ && (stalled || falling_slowly)) {
    result_.accepted_by = Convergence::AcceptedBy::floor;
    return true;
  }
  return false;
}

std::string residual_summary(const std::vector<double>& h, int iterations, double tolerance, double floor) {
  if (h.empty()) return fmt::format("no residual evaluated (tolerance {:.1e})", tolerance);
  double best = h.front();
  for (double r : h)
    if (r < best) best = r;
  return fmt::format("residual first {:.2e}, best {:.2e}, last {:.2e} after {} iterations (tolerance {:.1e}, "
                     "round-off floor {:.1e})",
                     h.front(), best, h.back(), iterations, tolerance, floor);
}

std::string ConvergenceTest::summary() const {
  return residual_summary(history_, result_.iterations, result_.tolerance, result_.floor);
}

}  // namespace rota::numerics
