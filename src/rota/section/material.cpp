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

// Voigt index of the symmetric pair (i, j) in the order [11, 22, 33, 23, 13, 12].
static int voigt(int i, int j) {
  if (i == j) return i;
  return 6 - i - j;  // (1,2)->3, (0,2)->4, (0,1)->5
}

Matrix6 rotate_stiffness(const Matrix6& C, const Eigen::Matrix3d& a) {
  // With engineering shear strains, C_IJ equals the tensor component C_ijkl, so the rotation is
  // the plain fourth-order tensor rotation C'_ijkl = a_ip a_jq a_kr a_ls C_pqrs.
  Matrix6 out = Matrix6::Zero();
  static const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  for (int I = 0; I < 6; ++I) {
    const int i = pairs[I][0], j = pairs[I][1];
    for (int J = 0; J < 6; ++J) {
      const int k = pairs[J][0], l = pairs[J][1];
      double sum = 0.0;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          const double apq = a(i, p) * a(j, q);
          if (apq == 0.0) continue;
          for (int r = 0; r < 3; ++r)
            for (int s = 0; s < 3; ++s) sum += apq * a(k, r) * a(l, s) * C(voigt(p, q), voigt(r, s));
        }
      out(I, J) = sum;
    }
  }
  return out;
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
