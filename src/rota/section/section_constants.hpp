#pragma once
// Modulus- and mass-weighted section constants of the beam model (docs/theory-section.md §9), by quadrature.
// eta = x2 (chordwise), zeta = x3 (flapwise); Q is the reduced 3x3 stiffness coupling the axial
// strain with the two transverse shears (zero in-plane stresses), Psi the out-of-plane warping
// per unit twist rate. Definitions: docs/theory-section.md.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "rota/section/section_mesh.hpp"

namespace rota::section {

// Reduced stiffness [Q] in the order [xx, x-zeta (13), x-eta (12)] from a 6x6 stiffness in
// section axes: the compliance restricted to those strains, inverted.
Eigen::Matrix3d reduced_stiffness(const Matrix6& C);

// element_stiffness: each element's 6x6 stiffness in section axes (SectionOperators).
std::map<std::string, double> section_constants(const SectionMesh& mesh, const Eigen::VectorXd& psi,
                                                const std::vector<Matrix6>& element_stiffness);

}  // namespace rota::section
