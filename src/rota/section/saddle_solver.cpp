#include "rota/section/saddle_solver.hpp"

#include <algorithm>
#include <vector>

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

// Fill-reducing ordering of the DOFs: nested dissection (METIS, through CHOLMOD) of the node
// graph, each node's three DOFs kept together. Ordering the node graph is about ten times
// cheaper than letting CHOLMOD order the DOF matrix, and as good. Empty on failure.
std::vector<int> node_blocked_ordering(const SparseMatrix& E, cholmod_common& common) {
  const int nodes = int(E.rows()) / 3;
  std::vector<std::vector<int>> adj(nodes);
  for (int k = 0; k < E.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(E, k); it; ++it) adj[it.col() / 3].push_back(int(it.row()) / 3);
  std::vector<int> p(nodes + 1, 0), i;
  for (int n = 0; n < nodes; ++n) {
    auto& a = adj[n];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    i.insert(i.end(), a.begin(), a.end());
    p[n + 1] = int(i.size());
  }
  cholmod_sparse A{};
  A.nrow = A.ncol = size_t(nodes);
  A.nzmax = i.size();
  A.p = p.data();
  A.i = i.data();
  A.stype = 1;  // symmetric, upper part used
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_PATTERN;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  std::vector<int> node_perm(nodes);
  if (!cholmod_metis(&A, nullptr, 0, 1, node_perm.data(), &common)) return {};
  std::vector<int> dof_perm(3 * size_t(nodes));
  for (int k = 0; k < nodes; ++k)
    for (int c = 0; c < 3; ++c) dof_perm[3 * k + c] = 3 * node_perm[k] + c;
  return dof_perm;
}
}  // namespace

Eigen::MatrixXd SaddleSolver::solve_e0(const Eigen::MatrixXd& b) const {
  if (perm_.size() == 0) return chol_.solve(b);
  return perm_.transpose() * Eigen::MatrixXd(chol_.solve(perm_ * b));
}

SaddleSolver::SaddleSolver(const SectionOperators& op, const SectionMesh& mesh) : n_(op.dofs) {
  const std::array<int, 4> pins = pin_dofs(mesh);
  const double kp = op.E.diagonal().cwiseAbs().maxCoeff();
  if (!(kp > 0.0)) throw ConvergenceError("section solver: the section has no stiffness");

  SparseMatrix E0 = op.E;
  for (int p : pins) E0.coeffRef(p, p) += kp;
  const std::vector<int> order = node_blocked_ordering(E0, chol_.cholmod());
  if (!order.empty()) {
    // new index of old DOF j: position of j in `order`
    Eigen::VectorXi inverse(n_);
    for (int k = 0; k < n_; ++k) inverse(order[k]) = k;
    perm_ = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>(inverse);
    SparseMatrix permuted;
    permuted = E0.selfadjointView<Eigen::Lower>().twistedBy(perm_);
    E0 = std::move(permuted);
    chol_.cholmod().nmethods = 1;
    chol_.cholmod().method[0].ordering = CHOLMOD_NATURAL;
  }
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
  X_ = solve_e0(B_);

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
    E0f = solve_e0(f);
    h -= X_.transpose() * f;
  }
  const Eigen::MatrixXd y = scale_.asDiagonal() * schur_.solve(scale_.asDiagonal() * h);
  w = -X_ * y;
  if (f.size() > 0) w += E0f;
  psi = y.topRows(6);
}

}  // namespace rota::section
