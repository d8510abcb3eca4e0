#include "rota/section/material.hpp"

#include <cmath>

namespace rota::section {

Material Material::isotropic(std::string name, double E, double nu, double density) {
  const double G = E / (2.0 * (1.0 + nu));
  return orthotropic(std::move(name), E, E, E, G, G, G, nu, nu, nu, density);
}

Material Material::orthotropic(std::string name, double E1, double E2, double E3, double G12,
                               double G13, double G23, double nu12, double nu13, double nu23,
                               double density) {
  // Build the compliance from engineering constants (it is the natural form) and invert it.
  Matrix6 S = Matrix6::Zero();
  S(0, 0) = 1.0 / E1;
  S(1, 1) = 1.0 / E2;
  S(2, 2) = 1.0 / E3;
  S(0, 1) = S(1, 0) = -nu12 / E1;
  S(0, 2) = S(2, 0) = -nu13 / E1;
  S(1, 2) = S(2, 1) = -nu23 / E2;
  S(3, 3) = 1.0 / G23;
  S(4, 4) = 1.0 / G13;
  S(5, 5) = 1.0 / G12;
  Material m;
  m.name = std::move(name);
  m.stiffness = S.inverse();
  m.stiffness = 0.5 * (m.stiffness + m.stiffness.transpose()).eval();
  m.density = density;
  return m;
}

Matrix6 Material::compliance() const { return stiffness.inverse(); }

bool Material::positive_definite() const {
  if (!stiffness.allFinite()) return false;
  if ((stiffness - stiffness.transpose()).norm() > 1e-9 * stiffness.norm()) return false;
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(stiffness);
  return eig.eigenvalues().minCoeff() > 1e-12 * eig.eigenvalues().maxCoeff();
}

Matrix6 rotate_stiffness(const Matrix6& C, const Eigen::Matrix3d& a) {
  // Bond's stress transformation M (sigma_B = M sigma_A in Voigt form); with engineering shear
  // strains eps_A = M^T eps_B, so C_B = M C_A M^T.
  static const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  Matrix6 M;
  for (int I = 0; I < 6; ++I) {
    const int i = pairs[I][0], j = pairs[I][1];
    for (int J = 0; J < 6; ++J) {
      const int p = pairs[J][0], q = pairs[J][1];
      M(I, J) = p == q ? a(i, p) * a(j, p) : a(i, p) * a(j, q) + a(i, q) * a(j, p);
    }
  }
  return M * C * M.transpose();
}

Eigen::Matrix3d ply_axes(double wall_angle_deg, double ply_angle_deg) {
  const double b = wall_angle_deg * M_PI / 180.0, t = ply_angle_deg * M_PI / 180.0;
  const Eigen::Vector3d e1(1.0, 0.0, 0.0);
  const Eigen::Vector3d s(0.0, std::cos(b), std::sin(b));
  const Eigen::Vector3d n = e1.cross(s);
  Eigen::Matrix3d axes;
  axes.col(0) = std::cos(t) * e1 + std::sin(t) * s;   // fibre
  axes.col(1) = -std::sin(t) * e1 + std::cos(t) * s;  // transverse, in the ply plane
  axes.col(2) = n;                                    // ply normal
  return axes;
}

}  // namespace rota::section
