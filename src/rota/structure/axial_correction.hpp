#pragma once
// The axial correction of a Newton trial state. With the exact kinematics a flap or lag
// deflection w needs the axial foreshortening u' = -w'^2/2 to keep the (stiff) axial strain
// small; a Newton step does not contain it (it is second order in the step), so its trial states
// carry spurious axial strains whose residual grows as EA w'^2 and makes the line search shorten
// every step. Each trial state is therefore corrected on the axial dofs alone (block Gauss-Seidel
// with the axial block of the tangent), which costs only residuals. Used by the static and the
// hover equilibrium.
#include <Eigen/Dense>
#include <vector>

#include "rota/beam/blade_model.hpp"

namespace rota::structure {

class AxialCorrection {
 public:
  // The axial dofs, and the bending dofs of a swept tip: the straight part's foreshortening
  // moves the tip along the blade axis, which in the tip's frame is partly lag (and flap, with
  // anhedral), so the tip must be free to follow.
  explicit AxialCorrection(const beam::BladeModel& model);

  // Factors the axial block of the tangent K (the full free-dof tangent).
  void factor(const Eigen::MatrixXd& K);

  // Up to `max_sweeps` axial-only corrections of q toward the axial residual `target` that the
  // linearized step predicts ((1 - step) R_axial at the start of the step: a short step is left
  // almost untouched and stays a descent direction), at least `min_sweeps`, stopped once the
  // axial equations no longer dominate the residual. R: the residual at q on entry, at the
  // corrected q on return.
  void correct(const beam::BladeModel& model, Eigen::VectorXd& q, Eigen::VectorXd& R, const Eigen::VectorXd& target,
               int min_sweeps, int max_sweeps) const;

  Eigen::VectorXd axial_part(const Eigen::VectorXd& R) const;
  bool empty() const { return dofs_.empty(); }

 private:
  std::vector<int> dofs_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  bool ok_ = false;
};

}  // namespace rota::structure
