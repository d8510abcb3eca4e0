// The saddle-point solver of the section (sparse Cholesky of the pinned stiffness plus a 16x16
// Schur complement) against the equations it must satisfy:
//   E w + R psi + D lam = f,  R^T w + A psi = g,  D^T w = 0.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "rota/section/saddle_solver.hpp"

using namespace rota;
using namespace rota::section;

TEST(SaddleSolver, SolutionSatisfiesTheConstrainedEquationsForRandomLoads) {
  // An anisotropic two-material section so that no block of the operators is zero.
  const Material a = Material::orthotropic("a", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6, 0.3, 0.3, 0.34, 1.0);
  const Material b = Material::isotropic("b", 10.6e6, 0.33, 1.0);
  SectionMesh mesh = test::square_user_mesh(1.0, 6, {{"a", a}, {"b", b}},
                                            [](double x2, double x3) { return x2 + 0.3 * x3 < 0.1 ? "a" : "b"; });
  for (auto& el : mesh.elements) el.ply_angle_deg = 30.0;
  const SectionOperators op = assemble_section_operators(mesh);
  const SaddleSolver solver(op, mesh);

  std::srand(7);
  const Eigen::MatrixXd f = Eigen::MatrixXd::Random(op.dofs, 3) * 1e6;
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(6, 3) * 1e6;
  Eigen::MatrixXd w, psi;
  solver.solve(f, g, w, psi);

  // Rigid-mode constraint and the psi rows hold to round-off.
  EXPECT_LT((op.D.transpose() * w).norm(), 1e-9 * (op.D.norm() * w.norm()));
  EXPECT_LT((op.R.transpose() * w + op.A * psi - g).norm(), 1e-9 * g.norm());
  // The w rows hold up to a force in the range of D (the multipliers): remove its projection.
  const Eigen::MatrixXd r = op.E * w + op.R * psi - f;
  const Eigen::MatrixXd lam = op.D.colPivHouseholderQr().solve(r);
  EXPECT_LT((r - op.D * lam).norm(), 1e-9 * f.norm());
}

TEST(SaddleSolver, DisconnectedMeshIsReportedNotSolved) {
  // Two squares that share no node: E0 stays singular, which must be an error, not garbage.
  const Material m = Material::isotropic("m", 1.0, 0.3, 1.0);
  SectionMesh mesh;
  mesh.materials = {m};
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {3, 0}, {3, 1}, {2, 1}};
  SectionElement e;
  e.nodes = {0, 1, 2, 3};
  mesh.elements.push_back(e);
  e.nodes = {4, 5, 6, 7};
  mesh.elements.push_back(e);
  EXPECT_THROW(analyze_section(mesh), ConvergenceError);
}
