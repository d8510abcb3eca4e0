#include "rota/section/section_solver.hpp"

#include <Eigen/UmfPackSupport>
#include <stdexcept>

#include "rota/core/error.hpp"
#include "rota/section/section_constants.hpp"
#include "rota/section/section_operators.hpp"
#include "rota/section/section_properties.hpp"

namespace rota::section {

const std::array<const char*, 6> kComponentNames = {
    "extension", "shear_x2", "shear_x3", "torsion", "bending_x2", "bending_x3"};

namespace {

// psi = r' + T r: the transverse shear strains contain the section rotations.
Matrix6 rotation_coupling() {
  Matrix6 T = Matrix6::Zero();
  T(1, 5) = -1.0;  // gamma12 = U2' - Theta3
  T(2, 4) = 1.0;   // gamma13 = U3' + Theta2
  return T;
}

// The saddle-point matrix [E R D; R^T A 0; D^T 0 0] shared by both orders of the central solution.
SparseMatrix saddle_matrix(const SectionOperators& op, double d_scale) {
  const int n = op.dofs;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(op.E.nonZeros() + 24 * n + 36);
  for (int k = 0; k < op.E.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(op.E, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 6; ++j) {
      if (op.R(i, j) != 0.0) {
        t.emplace_back(i, n + j, op.R(i, j));
        t.emplace_back(n + j, i, op.R(i, j));
      }
      if (op.D(i, j) != 0.0) {
        t.emplace_back(i, n + 6 + j, d_scale * op.D(i, j));
        t.emplace_back(n + 6 + j, i, d_scale * op.D(i, j));
      }
    }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (op.A(i, j) != 0.0) t.emplace_back(n + i, n + j, op.A(i, j));
  SparseMatrix K(n + 12, n + 12);
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  return K;
}

// A copy of the mesh without the nodes no element uses (they would make the system singular).
SectionMesh without_unused_nodes(const SectionMesh& mesh, std::vector<int>& kept) {
  std::vector<int> index(mesh.nodes.size(), -1);
  for (const auto& el : mesh.elements)
    for (int v : el.nodes) index.at(v) = 0;
  SectionMesh out = mesh;
  out.nodes.clear();
  kept.clear();
  for (size_t i = 0; i < index.size(); ++i)
    if (index[i] == 0) {
      index[i] = int(out.nodes.size());
      out.nodes.push_back(mesh.nodes[i]);
      kept.push_back(int(i));
    }
  for (auto& el : out.elements)
    for (int& v : el.nodes) v = index[v];
  return out;
}

SectionResult analyze_compact(const SectionMesh& mesh, const SolverOptions& options);

}  // namespace

SectionResult analyze_section(const SectionMesh& mesh, const SolverOptions& options) {
  if (mesh.elements.empty() || mesh.nodes.empty()) throw std::invalid_argument("empty section mesh");
  std::vector<int> kept;
  const SectionMesh compact = without_unused_nodes(mesh, kept);
  if (kept.size() == mesh.nodes.size()) return analyze_compact(mesh, options);
  SectionResult res = analyze_compact(compact, options);
  for (auto& w : res.warping) {
    Eigen::MatrixX3d full = Eigen::MatrixX3d::Zero(mesh.nodes.size(), 3);
    for (size_t i = 0; i < kept.size(); ++i) full.row(kept[i]) = w.row(i);
    w = full;
  }
  res.node_count = int(compact.nodes.size());
  return res;
}

namespace {

SectionResult analyze_compact(const SectionMesh& mesh, const SolverOptions& options) {
  const SectionOperators op = assemble_section_operators(mesh);
  const int n = op.dofs;

  // Scale the constraint rows to the size of the stiffness so that the pivots are balanced.
  const double e_scale = op.E.diagonal().cwiseAbs().maxCoeff();
  const double d_max = op.D.cwiseAbs().maxCoeff();
  const double d_scale = d_max > 0 ? e_scale / d_max : 1.0;

  // UMFPACK: its column ordering sets the 12 dense rows and columns aside, so the fill stays
  // that of the 2-D mesh.
  // UMFPACK's solve reads the matrix again, so it must outlive `lu`.
  const SparseMatrix saddle = saddle_matrix(op, d_scale);
  Eigen::UmfPackLU<SparseMatrix> lu;
  lu.compute(saddle);
  if (lu.info() != Eigen::Success)
    throw ConvergenceError(
        "section solver: the warping system is singular; check that the mesh is connected and every "
        "material is stiff");

  const Matrix6 T = rotation_coupling();
  // First order (gradients along x1): [w1; psi1] from the shear forces, theta' = T^T theta.
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 12, 6);
  rhs.block(n, 0, 6, 6) = T.transpose();
  const Eigen::MatrixXd s1 = lu.solve(rhs);
  const Eigen::MatrixXd W1 = s1.topRows(n);
  const Matrix6 P1 = s1.block(n, 0, 6, 6);
  // Zeroth order: [w0; psi0] for unit resultants theta0 at the section.
  rhs.setZero();
  rhs.topRows(n) = (op.C - SparseMatrix(op.C.transpose())) * W1 + op.L * P1;
  rhs.block(n, 0, 6, 6) = Matrix6::Identity() - op.L.transpose() * W1;
  const Eigen::MatrixXd s0 = lu.solve(rhs);
  const Eigen::MatrixXd W0 = s0.topRows(n);
  const Matrix6 P0 = s0.block(n, 0, 6, 6);
  if (!W0.allFinite() || !P0.allFinite() || !W1.allFinite())
    throw ConvergenceError("section solver: the warping solution is not finite; check the materials");

  // Compliance from the strain energy per unit length of the central solution.
  const Eigen::MatrixXd EW0 = op.E * W0, CW0 = op.C * W0, MW1 = op.M * W1;
  Matrix6 F = P0.transpose() * op.A * P0 + W0.transpose() * op.R * P0 + P0.transpose() * op.R.transpose() * W0 +
              W1.transpose() * op.L * P0 + P0.transpose() * op.L.transpose() * W1 + W0.transpose() * EW0 +
              W1.transpose() * CW0 + CW0.transpose() * W1 + W1.transpose() * MW1;
  F = 0.5 * (F + F.transpose()).eval();

  SectionResult res;
  res.compliance = F;
  res.stiffness = F.inverse();
  res.stiffness = 0.5 * (res.stiffness + res.stiffness.transpose()).eval();
  res.node_count = int(mesh.nodes.size());
  res.element_count = int(mesh.elements.size());
  for (int j = 0; j < 6; ++j) {
    res.warping[j].resize(mesh.nodes.size(), 3);
    for (size_t i = 0; i < mesh.nodes.size(); ++i)
      for (int c = 0; c < 3; ++c) res.warping[j](i, c) = W0(3 * i + c, j);
  }
  fill_section_properties(mesh, res);

  if (options.compute_constants) {
    // Warping under a unit twist rate with every other generalized strain held at zero:
    // the out-of-plane warping function Psi of the beam model. From the unit-resultant solutions
    // of the zeroth-order system, [E R D; R^T A 0][w; psi] = [0; theta].
    rhs.setZero();
    rhs.block(n, 0, 6, 6) = Matrix6::Identity();
    const Eigen::MatrixXd sg = lu.solve(rhs);
    const Matrix6 G = sg.block(n, 0, 6, 6);
    const Eigen::VectorXd theta = G.fullPivLu().solve(Vector6::Unit(3));
    const Eigen::VectorXd w_twist = sg.topRows(n) * theta;
    Eigen::VectorXd psi(mesh.nodes.size());
    for (size_t i = 0; i < mesh.nodes.size(); ++i) psi(i) = w_twist(3 * i);
    res.constants = section_constants(mesh, psi);
  }
  return res;
}

}  // namespace

}  // namespace rota::section
