#pragma once
// The finite-element operators of the Giavotto/BECAS section theory.
//
// The displacement of a point of the section is u = Z(x2, x3) r(x1) + N(x2, x3) w(x1):
// a rigid section motion r = [U1, U2, U3, Theta1, Theta2, Theta3] plus a nodal warping field w.
// The strain (Voigt [11, 22, 33, 23, 13, 12], engineering shears) is
//   e = S Z psi + B N w + S N w',     ' = d/dx1,
// where psi are the six generalized strains, B the in-plane derivative operator and S picks the
// x1-derivatives. Integrating e^T C e over the section gives the matrices below.
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "rota/section/section_mesh.hpp"

namespace rota::section {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct SectionOperators {
  int dofs = 0;              // 3 per node
  SparseMatrix E;            // int (BN)^T C (BN)
  SparseMatrix C;            // int (SN)^T C (BN)
  SparseMatrix M;            // int (SN)^T C (SN)
  Eigen::MatrixXd R;         // int (BN)^T C (SZ), dofs x 6
  Eigen::MatrixXd L;         // int (SN)^T C (SZ), dofs x 6
  Eigen::MatrixXd D;         // int N^T Z, dofs x 6: the warping carries no rigid section motion
  Matrix6 A = Matrix6::Zero();  // int (SZ)^T C (SZ)
  std::vector<Matrix6> element_stiffness;  // C of each element in section axes
};

// Rigid section modes at a point: 3 x 6.
Eigen::Matrix<double, 3, 6> rigid_modes(double x2, double x3);

// Elastic stiffness of each element in section axes (its material rotated by its ply and wall angles).
std::vector<Matrix6> element_stiffnesses(const SectionMesh& mesh);

SectionOperators assemble_section_operators(const SectionMesh& mesh);

}  // namespace rota::section
