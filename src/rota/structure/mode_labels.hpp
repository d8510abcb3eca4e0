#pragma once
// Naming a mode of the blade from its shape: the kinetic-energy share of each field (flap, lag,
// torsion, axial) with the mass matrix, the dominant one giving the letter, and the rank among
// the modes of that letter the number ("2F": the second flap-dominated mode).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rota/beam/blade_model.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::structure {

Participation participation(const beam::BladeModel& model, const Eigen::MatrixXd& M, const Eigen::VectorXcd& x);
char dominant_field(const Participation& p);
// The energies scaled to shares that sum to 1 (unchanged when all are zero).
Participation normalized(Participation p);
// "1F", "1L", "2F", ... for letters given in ascending frequency order.
std::vector<std::string> numbered_labels(const std::vector<char>& letters);

}  // namespace rota::structure
