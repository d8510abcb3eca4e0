#include "rota/section/saddle_solver.hpp"

#include "rota/core/error.hpp"

namespace rota::section {

namespace {
// Four degrees of freedom that hold the rigid modes of E: u1, u2, u3 of one node and the in-plane
// component of a far node across which the section would rotate about x1.
std::array<int, 4> pin_dofs(const SectionMesh& mesh) {
  const int a = 0;
  int b = 0;
  double far = -1.0;
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    const double d = (mesh.nodes[i] - mesh.nodes[a]).squaredNorm();
    if (d > far) far = d, b = int(i);
  }
  const Eigen::Vector2d ab = mesh.nodes[b] - mesh.nodes[a];
  const int in_plane = std::abs(ab.x()) >= std::abs(ab.y()) ? 2 : 1;  // u3 if apart along x2
  return {3 * a, 3 * a + 1, 3 * a + 2, 3 * b + in_plane};
}
}  // namespace

SaddleSolver::SaddleSolver(const SectionOperators& op, const SectionMesh& mesh) : n_(op.dofs) {
  const std::array<int, 4> pins = pin_dofs(mesh);
  const double kp = op.E.diagonal().cwiseAbs().maxCoeff();
  if (!(kp > 0.0)) throw ConvergenceError("section solver: the section has no stiffness");

  SparseMatrix E0 = op.E;
  for (int p : pins) E0.coeffRef(p, p) += kp;
  chol_.compute(E0);
  if (chol_.info() != Eigen::Success)
    throw ConvergenceError(
        "section solver: the warping stiffness is singular; check that the mesh is one connected "
        "piece and that every material has stiffness");

  // Constraint columns scaled to the stiffness so that the Schur complement is balanced.
  const double dmax = op.D.cwiseAbs().maxCoeff();
  const double ds = dmax > 0 ? kp / dmax : 1.0;
  B_ = Eigen::MatrixXd::Zero(n_, 16);
  B_.leftCols(6) = op.R;
  B_.middleCols(6, 6) = ds * op.D;
  // Pin-force unknowns scaled by kp: rows -kp U^T w + kp mu = 0, so that mu = U^T w.
  for (int k = 0; k < 4; ++k) B_(pins[k], 12 + k) = -kp;
  X_ = chol_.solve(B_);

  Eigen::MatrixXd S = -B_.transpose() * X_;
  S.topLeftCorner(6, 6) += op.A;
  for (int k = 0; k < 4; ++k) S(12 + k, 12 + k) += kp;
  // The blocks of S differ by many orders of magnitude (the multiplier block grows with the
  // square of the node count); equilibrate it symmetrically before the LU.
  scale_ = Eigen::VectorXd::Ones(16);
  for (int pass = 0; pass < 4; ++pass) {
    const Eigen::MatrixXd Ss = scale_.asDiagonal() * S * scale_.asDiagonal();
    for (int i = 0; i < 16; ++i) {
      const double m = Ss.row(i).cwiseAbs().maxCoeff();
      if (m > 0) scale_(i) /= std::sqrt(m);
    }
  }
  schur_.compute(scale_.asDiagonal() * (0.5 * (S + S.transpose())) * scale_.asDiagonal());
  if (!schur_.isInvertible())
    throw ConvergenceError("section solver: the section equations are singular (degenerate section)");
}

void SaddleSolver::solve(const Eigen::MatrixXd& f, const Eigen::MatrixXd& g, Eigen::MatrixXd& w,
                         Eigen::MatrixXd& psi) const {
  const Eigen::Index m = g.cols();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(16, m);
  h.topRows(6) = g;
  Eigen::MatrixXd E0f;
  if (f.size() > 0) {
    E0f = chol_.solve(f);
    h -= X_.transpose() * f;
  }
  const Eigen::MatrixXd y = scale_.asDiagonal() * schur_.solve(scale_.asDiagonal() * h);
  w = -X_ * y;
  if (f.size() > 0) w += E0f;
  psi = y.topRows(6);
}

}  // namespace rota::section
