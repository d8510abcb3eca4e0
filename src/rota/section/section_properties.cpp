#include "rota/section/section_properties.hpp"

#include <cmath>

#include "rota/section/quad_points.hpp"
#include "rota/section/section_operators.hpp"

namespace rota::section {

namespace {
Eigen::Matrix2d rotation(double angle_deg) {
  const double a = angle_deg * M_PI / 180.0;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}
const int kClassical[4] = {0, 3, 4, 5};  // extension, torsion, bending x2, bending x3
}  // namespace

Matrix6 strain_transformation(const Eigen::Vector2d& p, double angle_deg) {
  // Same strain field, new reference: gamma11' = gamma11 + p3 k2 - p2 k3,
  // (gamma12', gamma13') = R^T (gamma12 - p3 k1, gamma13 + p2 k1), kappa' = rotated kappa.
  const Eigen::Matrix2d Rt = rotation(angle_deg).transpose();
  Matrix6 P = Matrix6::Zero();
  P(0, 0) = 1.0;
  P(0, 4) = p(1);
  P(0, 5) = -p(0);
  Eigen::Matrix<double, 2, 3> shear;
  shear << 1.0, 0.0, -p(1), 0.0, 1.0, p(0);  // acting on (gamma12, gamma13, kappa1)
  P.block<2, 3>(1, 1) = Rt * shear;
  P(3, 3) = 1.0;
  P.block<2, 2>(4, 4) = Rt;
  return P;
}

Matrix6 displacement_transformation(const Eigen::Vector2d& p, double angle_deg) {
  // The displacement of the new reference point is U + Theta x p, all in the rotated axes.
  Eigen::Matrix3d R3 = Eigen::Matrix3d::Identity();
  R3.block<2, 2>(1, 1) = rotation(angle_deg);
  Eigen::Matrix3d cross_p;  // Theta x p = -p x Theta
  const Eigen::Vector3d p3(0.0, p(0), p(1));
  cross_p << 0, -p3(2), p3(1), p3(2), 0, -p3(0), -p3(1), p3(0), 0;
  Matrix6 P = Matrix6::Zero();
  P.block<3, 3>(0, 0) = R3.transpose();
  P.block<3, 3>(0, 3) = -R3.transpose() * cross_p;
  P.block<3, 3>(3, 3) = R3.transpose();
  return P;
}

Matrix6 transform_stiffness(const Matrix6& K, const Eigen::Vector2d& origin, double angle_deg) {
  // Energy is invariant: psi^T K psi = psi'^T K' psi', psi' = P psi.
  const Matrix6 Pinv = strain_transformation(origin, angle_deg).inverse();
  return Pinv.transpose() * K * Pinv;
}

Matrix6 transform_mass(const Matrix6& M, const Eigen::Vector2d& origin, double angle_deg) {
  const Matrix6 Pinv = displacement_transformation(origin, angle_deg).inverse();
  return Pinv.transpose() * M * Pinv;
}

Matrix4 classical_stiffness(const Matrix6& F) {
  // Zero shear forces: the classical (Euler-Bernoulli-like) stiffness is the inverse of the
  // compliance restricted to extension, torsion and the two bendings.
  Matrix4 Fc;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Fc(i, j) = F(kClassical[i], kClassical[j]);
  Matrix4 K = Fc.inverse();
  return 0.5 * (K + K.transpose());
}

Eigen::Vector2d shear_center(const Matrix6& F) {
  // A shear force through the shear centre produces no twist at the section.
  return {-F(3, 2) / F(3, 3), F(3, 1) / F(3, 3)};
}

Eigen::Vector2d tension_center(const Matrix6& F) {
  // An axial force through the tension centre produces no bending curvature:
  // kappa_k = F(k,0) N + F(k,4) N x3 - F(k,5) N x2 = 0 for k = kappa2, kappa3.
  Eigen::Matrix2d a;
  a << -F(4, 5), F(4, 4), -F(5, 5), F(5, 4);
  return a.fullPivLu().solve(Eigen::Vector2d(-F(4, 0), -F(5, 0)));
}

void fill_section_properties(const SectionMesh& mesh, SectionResult& res) {
  res.area = 0.0;
  res.mass_matrix.setZero();
  for (const auto& el : mesh.elements) {
    const double rho = mesh.materials.at(el.material).density;
    for_each_quad_point(mesh, el, [&](const auto& p) {
      const auto Z = rigid_modes(p.x(0), p.x(1));
      res.area += p.weight;
      res.mass_matrix.noalias() += (p.weight * rho) * Z.transpose() * Z;
    });
  }
  res.mass_per_length = res.mass_matrix(0, 0);
  if (res.mass_per_length > 0.0)
    res.mass_center = Eigen::Vector2d(res.mass_matrix(2, 3), -res.mass_matrix(1, 3)) / res.mass_per_length;
  else
    res.mass_center.setZero();

  const Matrix6& F = res.compliance;
  res.stiffness_4x4 = classical_stiffness(F);
  res.shear_center = shear_center(F);
  res.tension_center = tension_center(F);

  // Principal bending axes: the rotation about the tension centre that uncouples the two
  // classical bending stiffnesses.
  const Matrix6 Ktc = transform_stiffness(res.stiffness, res.tension_center, 0.0);
  const Matrix4 K4 = classical_stiffness(Ktc.inverse());
  const double b22 = K4(2, 2), b33 = K4(3, 3), b23 = K4(2, 3);
  res.principal_axis_deg = (std::abs(b23) <= 1e-12 * (std::abs(b22) + std::abs(b33)))
                               ? 0.0
                               : 0.5 * std::atan2(2.0 * b23, b22 - b33) * 180.0 / M_PI;
  if (res.principal_axis_deg > 45.0) res.principal_axis_deg -= 90.0;
  if (res.principal_axis_deg <= -45.0) res.principal_axis_deg += 90.0;
}

}  // namespace rota::section
