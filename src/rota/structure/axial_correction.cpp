#include "rota/structure/axial_correction.hpp"

#include <algorithm>
#include <cmath>

namespace rota::structure {

AxialCorrection::AxialCorrection(const beam::BladeModel& model) {
  const auto& field = model.dof_fields();
  const auto& tip = model.dof_map().in_tip;
  for (int i = 0; i < model.dofs(); ++i)
    if (field[i] == beam::DofField::axial ||
        (tip[i] && (field[i] == beam::DofField::lag || field[i] == beam::DofField::flap)))
      dofs_.push_back(i);
}

void AxialCorrection::factor(const Eigen::MatrixXd& K) {
  if (dofs_.empty()) return;
  Eigen::MatrixXd Ka(dofs_.size(), dofs_.size());
  for (size_t a = 0; a < dofs_.size(); ++a)
    for (size_t b = 0; b < dofs_.size(); ++b) Ka(a, b) = K(dofs_[a], dofs_[b]);
  ldlt_.compute(Ka);
  ok_ = ldlt_.info() == Eigen::Success;
}

void AxialCorrection::correct(const beam::BladeModel& model, Eigen::VectorXd& q, Eigen::VectorXd& R,
                              const Eigen::VectorXd& target, int min_sweeps, int max_sweeps) const {
  if (!ok_) return;
  for (int k = 0; k < max_sweeps; ++k) {
    const Eigen::VectorXd Ra = axial_part(R) - target;
    const double other = std::sqrt(std::max(0.0, R.squaredNorm() - axial_part(R).squaredNorm()));
    if (k >= min_sweeps && Ra.norm() <= 0.1 * other) break;
    const Eigen::VectorXd d = ldlt_.solve(-Ra);
    if (!d.allFinite()) break;
    for (size_t a = 0; a < dofs_.size(); ++a) q(dofs_[a]) += d(a);
    R = model.static_residual(q);
  }
}

Eigen::VectorXd AxialCorrection::axial_part(const Eigen::VectorXd& R) const {
  Eigen::VectorXd Ra(dofs_.size());
  for (size_t a = 0; a < dofs_.size(); ++a) Ra(a) = R(dofs_[a]);
  return Ra;
}

}  // namespace rota::structure
