#include "rota/section/saddle_solver.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/core/resource_error.hpp"
#include "rota/section/dof_ordering.hpp"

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

// The lower triangle of E0 = E + kp at the pinned DOFs (all that the factorization reads), without
// E's exact zeros (isotropic plies decouple u1 from u2, u3), which would cost fill in the factor.
SparseMatrix pinned_stiffness(const SparseMatrix& E, const std::array<int, 4>& pins, double kp) {
  if (!E.isCompressed()) throw std::logic_error("pinned_stiffness: E must be compressed");
  const int n = int(E.cols());
  SparseMatrix E0(n, n);
  E0.resizeNonZeros(int(E.nonZeros()));
  const int *outer = E.outerIndexPtr(), *inner = E.innerIndexPtr();
  const double* value = E.valuePtr();
  int *outer0 = E0.outerIndexPtr(), *inner0 = E0.innerIndexPtr();
  double* value0 = E0.valuePtr();
  int k = 0;
  for (int j = 0; j < n; ++j) {
    outer0[j] = k;
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      if (inner[p] < j) continue;
      double v = value[p];
      if (inner[p] == j)
        for (int pin : pins)
          if (pin == j) v += kp;
      if (v != 0.0) inner0[k] = inner[p], value0[k++] = v;
    }
  }
  outer0[n] = k;
  E0.data().resize(k);
  return E0;
}

}  // namespace

SaddleSolver::SaddleSolver(const SectionOperators& op, const SectionMesh& mesh)
    : SaddleSolver(op, mesh, node_blocked_ordering(node_graph(mesh))) {}

SaddleSolver::SaddleSolver(const SectionOperators& op, const SectionMesh& mesh, const std::vector<int>& order)
    : n_(op.dofs) {
  const std::array<int, 4> pins = pin_dofs(mesh);
  const double kp = op.E.diagonal().cwiseAbs().maxCoeff();
  if (!(kp > 0.0)) throw ConvergenceError("section solver: the section has no stiffness");

  const SparseMatrix E0 = pinned_stiffness(op.E, pins, kp);
  chol_ = std::make_unique<SparseCholesky>(E0, order);
  if (chol_->out_of_memory())
    throw ResourceError("section solver: out of memory factoring the warping stiffness of " + std::to_string(n_) +
                        " unknowns; the section mesh is too fine for this machine (coarser `mesh` settings)");
  if (!chol_->ok())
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
  X_ = chol_->solve(B_);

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
    E0f = chol_->solve(f);
    h -= X_.transpose() * f;
  }
  const Eigen::MatrixXd y = scale_.asDiagonal() * schur_.solve(scale_.asDiagonal() * h);
  w = -X_ * y;
  if (f.size() > 0) w += E0f;
  psi = y.topRows(6);
}

}  // namespace rota::section
