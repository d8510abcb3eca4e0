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
  // One pass over the columns of K (contiguous): R(a, b) += c_i c_j K(i, j) for each (a, c_i) of
  // row i and (b, c_j) of column j. Most full dofs are one free dof with coefficient 1, in runs
  // of consecutive full dofs that are consecutive free dofs: those rows are added as whole
  // segments (vectorized, zeros included: adding them changes nothing); the others (`general`)
  // one by one, their zeros skipped.
  struct Run {
    int full, free, length;
  };
  std::vector<Run> runs;
  std::vector<int> general;
  for (int i = 0; i < full_count; ++i) {
    const auto& t = to_free[i];
    if (t.size() == 1 && t[0].second == 1.0) {
      const int a = t[0].first;
      if (!runs.empty() && runs.back().full + runs.back().length == i && runs.back().free + runs.back().length == a)
        ++runs.back().length;
      else
        runs.push_back({i, a, 1});
    } else if (!t.empty()) {
      general.push_back(i);
    }
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(free_count, free_count);
  for (int j = 0; j < full_count; ++j) {
    const auto& cols = to_free[j];
    if (cols.empty()) continue;
    const auto Kj = K.col(j);
    for (const auto& [b, cj] : cols) {
      auto Rb = R.col(b);
      for (const Run& r : runs) Rb.segment(r.free, r.length) += cj * Kj.segment(r.full, r.length);
      for (int i : general) {
        const double v = Kj(i);
        if (v == 0.0) continue;
        for (const auto& [a, ci] : to_free[i]) Rb(a) += cj * (ci * v);
      }
    }
  }
  return R;
}

}  // namespace rota::beam
