#pragma once
// Linear elastic materials of the section analysis and their rotation into section axes.
//
// Voigt order used everywhere in ROTA: [11, 22, 33, 23, 13, 12] with engineering shear strains
// (gamma_ij = 2 eps_ij). In material axes 1 is the fibre, 2 the transverse direction in the ply
// plane, 3 the ply normal.
#include <Eigen/Dense>
#include <string>

namespace rota::section {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct Material {
  std::string name;
  Matrix6 stiffness = Matrix6::Zero();  // C in material axes
  double density = 0.0;                 // mass per unit volume

  // Isotropic: E, nu.
  static Material isotropic(std::string name, double E, double nu, double density);
  // Orthotropic engineering constants in material axes (nu_ij = -eps_j / eps_i under sigma_i).
  static Material orthotropic(std::string name, double E1, double E2, double E3, double G12,
                              double G13, double G23, double nu12, double nu13, double nu23,
                              double density);
  // Compliance S = C^-1 in material axes.
  Matrix6 compliance() const;
  // True when C is symmetric positive definite (a physically admissible material).
  bool positive_definite() const;
};

// Rotation of a 6x6 Voigt stiffness (engineering shear) from frame A to frame B.
// `axes` holds in its columns the unit vectors of frame A expressed in frame B.
Matrix6 rotate_stiffness(const Matrix6& C, const Eigen::Matrix3d& axes);

// Material axes of a ply, expressed in section axes (x1 beam axis, x2 chordwise, x3 flapwise).
// wall_angle_deg: direction of the wall coordinate s in the section plane, from x2 toward x3.
// ply_angle_deg: fibre angle in the wall plane, from x1 toward s.
// Columns: fibre, in-plane transverse, wall normal (x1 x s).
Eigen::Matrix3d ply_axes(double wall_angle_deg, double ply_angle_deg);

}  // namespace rota::section
