#pragma once
// Two-dimensional finite-element cross-section analysis (Giavotto / BECAS type): in-plane and
// out-of-plane warping of an arbitrary anisotropic section, giving the 6x6 Timoshenko stiffness.
//
// Generalized strains and stress resultants, in ROTA's fixed order about the section origin:
//   [extension gamma11, shear gamma12, shear gamma13, torsion kappa1, bending kappa2, bending kappa3]
//   [axial force N1,   shear T2,      shear T3,      torque M1,     moment M2,      moment M3]
// with the axial strain eps11 = gamma11 + x3 kappa2 - x2 kappa3 (x3 flapwise up, x2 chordwise).
#include <Eigen/Dense>
#include <array>
#include <map>
#include <string>

#include "rota/section/section_mesh.hpp"

namespace rota::section {

using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct SectionResult {
  Matrix6 stiffness = Matrix6::Zero();    // Timoshenko, about the origin, in the order above
  Matrix6 compliance = Matrix6::Zero();   // its inverse
  Matrix4 stiffness_4x4 = Matrix4::Zero();  // classical: [extension, torsion, kappa2, kappa3]
  Matrix6 mass_matrix = Matrix6::Zero();  // per unit length, conjugate to [u1, u2, u3, theta1, theta2, theta3]
  Eigen::Vector2d shear_center = Eigen::Vector2d::Zero();
  Eigen::Vector2d tension_center = Eigen::Vector2d::Zero();
  Eigen::Vector2d mass_center = Eigen::Vector2d::Zero();
  double area = 0.0;
  double mass_per_length = 0.0;
  double principal_axis_deg = 0.0;  // principal bending axes, from x2 toward x3, about the tension centre
  // Nodal warping displacements (n_nodes x 3: u1, u2, u3) at the section for each unit stress
  // resultant of the order above (the central Saint-Venant solution).
  std::array<Eigen::MatrixX3d, 6> warping;
  // Named modulus- and mass-weighted constants of the beam model (docs/theory-section.md §9).
  std::map<std::string, double> constants;
  int node_count = 0;
  int element_count = 0;
};

struct SolverOptions {
  bool compute_constants = true;
};

SectionResult analyze_section(const SectionMesh& mesh, const SolverOptions& options = {});

// Stiffness (or compliance-consistent) matrix re-expressed about a new reference point and axes:
// origin moved to `origin` (x2, x3) and axes rotated by `angle_deg` about x1 (from x2 toward x3).
Matrix6 transform_stiffness(const Matrix6& K, const Eigen::Vector2d& origin, double angle_deg);
Matrix6 transform_mass(const Matrix6& M, const Eigen::Vector2d& origin, double angle_deg);

// Names of the six components, in order, for outputs.
extern const std::array<const char*, 6> kComponentNames;

}  // namespace rota::section
