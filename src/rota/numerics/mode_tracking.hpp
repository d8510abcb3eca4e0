#pragma once
// Following modes from one solution to the next by the correlation of their eigenvectors (modal
// assurance criterion, MAC), so that branches that cross in frequency keep their identity. Used
// by the fan diagram (across rotor speeds) and by parameter sweeps.
#include <Eigen/Dense>
#include <vector>

namespace rota::numerics {

// |a^H b|^2 / (|a|^2 |b|^2): 1 for proportional vectors (any complex scale), 0 for orthogonal
// ones; 0 when either vector is zero. a and b must have the same length.
double complex_mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// For each row of `correlation` (a branch), the column (a candidate mode) it is matched with,
// or -1. Greedy by decreasing correlation: the best-correlated pair is matched first, then the
// best among the rest, each branch and each candidate used once. NaN entries are never matched
// (a branch with no previous vector gives a row of NaN). Ties go to the lower branch, then mode.
std::vector<int> assign_by_correlation(const Eigen::MatrixXd& correlation);

}  // namespace rota::numerics
