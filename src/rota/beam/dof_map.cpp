#include "rota/beam/dof_map.hpp"

namespace rota::beam {

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& q) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(full_count);
  for (int i = 0; i < full_count; ++i)
    for (const auto& [a, c] : to_free[i]) Q(i) += c * q(a);
  return Q;
}

Eigen::VectorXd DofMap::reduce(const Eigen::VectorXd& r) const {
  Eigen::VectorXd R = Eigen::VectorXd::Zero(free_count);
  for (int i = 0; i < full_count; ++i)
    for (const auto& [a, c] : to_free[i]) R(a) += c * r(i);
  return R;
}

Eigen::MatrixXd DofMap::reduce(const Eigen::MatrixXd& K) const {
  // One pass over the columns of K (contiguous), skipping its zeros (the finite-element matrices
  // are banded): R(a, b) += c_i c_j K(i, j) for each (a, c_i) of row i and (b, c_j) of column j.
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(free_count, free_count);
  for (int j = 0; j < full_count; ++j) {
    const auto& cols = to_free[j];
    if (cols.empty()) continue;
    const double* Kj = K.col(j).data();
    for (int i = 0; i < full_count; ++i) {
      const double v = Kj[i];
      if (v == 0.0) continue;
      for (const auto& [a, ci] : to_free[i]) {
        const double cv = ci * v;
        for (const auto& [b, cj] : cols) R(a, b) += cj * cv;
      }
    }
  }
  return R;
}

}  // namespace rota::beam
