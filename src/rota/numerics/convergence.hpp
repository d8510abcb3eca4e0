#pragma once
// When an iterative solution is converged: its residual below the requested tolerance, or at the
// round-off floor of the residual's own arithmetic and no longer falling. Shared by every
// Newton-type loop (static, hover, forward flight, time marching, frequency tuning).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace rota::numerics {

// The floor of a residual whose terms are of size `term_scale` (in the residual's units):
// kFloorSafety * eps * term_scale. The factor covers the accumulation of round-off over the sums
// of an element and the assembly (a few tens of terms per entry, errors growing as the square
// root of their count: ~5) and the conditioning of the step that lands at the floor (~3).
constexpr double kFloorSafety = 16.0;
double roundoff_floor(double term_scale);
// The size of the terms K_ij q_j of each row of K q, root-sum-square (rounding errors of
// independent terms add so): how far the residual moves when q is rounded to its representation,
// the floor of a residual whose tangent is K at the state q (the elastic forces of the blade).
Eigen::VectorXd product_terms(const Eigen::MatrixXd& K, const Eigen::VectorXd& q);
// A residual within this factor of its floor is at the floor.
constexpr double kFloorBand = 4.0;
// A step that reduces the residual by less than this factor has stalled.
constexpr double kStallRatio = 0.5;

struct Convergence {
  enum class AcceptedBy { tolerance, floor };
  double residual = 0.0;   // at the solution, in the units of the tolerance
  double floor = 0.0;      // round-off floor estimated there, same units
  double tolerance = 0.0;  // requested
  int iterations = 0;
  AcceptedBy accepted_by = AcceptedBy::tolerance;
};
std::string accepted_by_name(Convergence::AcceptedBy a);  // "tolerance", "floor"

// One residual of a loop (a loop may have several, e.g. the blade's and the trim equations').
struct ResidualPart {
  double residual = 0.0, floor = 0.0, tolerance = 0.0;
};

// The convergence decision of one iteration, with its record. Each iteration calls check() with
// the residual(s) at the current state; `stalled` tells that the loop itself knows the residual can
// fall no further (a step with a fresh Jacobian found no descent). The test also counts a stall
// when the measure max(residual / max(tolerance, floor)) fell by less than kStallRatio since the
// last check.
class ConvergenceTest {
 public:
  // Converged: all parts below their tolerance, or at their floor (within kFloorBand) and stalled.
  bool check(const std::vector<ResidualPart>& parts, int iterations, bool stalled = false);
  bool check(const ResidualPart& part, int iterations, bool stalled = false) {
    return check(std::vector<ResidualPart>{part}, iterations, stalled);
  }
  // The last check's parts all within their tolerance or the floor band (regardless of a stall).
  bool at_floor() const { return within_; }
  const Convergence& result() const { return result_; }
  // The residual after each check (the governing part's).
  const std::vector<double>& history() const { return history_; }
  // "residual first 1.2e-01, best 3.4e-10, last 5.6e-10 after 30 iterations (tolerance 1e-12,
  // round-off floor 2.0e-13)"
  std::string summary() const;

 private:
  std::vector<double> history_;
  Convergence result_;
  double previous_measure_ = -1.0;
  bool within_ = false;
};

// The short summary of a residual history (first, best, last) for non-convergence messages.
std::string residual_summary(const std::vector<double>& history, int iterations, double tolerance, double floor);

}  // namespace rota::numerics
