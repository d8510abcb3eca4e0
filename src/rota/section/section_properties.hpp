#pragma once
// Section properties derived from the stiffness and from mass integrals: centres, principal axes,
// the 6x6 mass matrix, and re-expression about other reference points and axes.
#include "rota/section/section_solver.hpp"

namespace rota::section {

// Area, mass, mass centre, mass matrix (by quadrature over the mesh); classical 4x4, shear and
// tension centres and principal axes (from res.compliance). res.compliance must be set.
void fill_section_properties(const SectionMesh& mesh, SectionResult& res);

// psi' = P psi: the generalized strains about `origin` in axes rotated by `angle_deg`.
Matrix6 strain_transformation(const Eigen::Vector2d& origin, double angle_deg);
// r' = P r: the rigid section displacements about `origin` in axes rotated by `angle_deg`.
Matrix6 displacement_transformation(const Eigen::Vector2d& origin, double angle_deg);

Matrix4 classical_stiffness(const Matrix6& compliance);
Eigen::Vector2d shear_center(const Matrix6& compliance);
Eigen::Vector2d tension_center(const Matrix6& compliance);

}  // namespace rota::section
