#include "rota/beam/dof_map.hpp"

#include <cstdint>
#include <cstring>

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

namespace {

// some of x[0..3] is not zero (any bits but the sign's set)
bool any_nonzero4(const double* x) {
  std::uint64_t b[4];
  std::memcpy(b, x, sizeof b);
  return (((b[0] | b[1]) | (b[2] | b[3])) << 1) != 0;
}

}  // namespace

Eigen::MatrixXd DofMap::reduce(const Eigen::MatrixXd& K) const {
  // One pass over the columns of K (contiguous), skipping its zeros four at a time (the
  // finite-element matrices are banded): R(a, b) += c_i c_j K(i, j) for each (a, c_i) of row i and
  // (b, c_j) of column j. Most full dofs are one free dof with coefficient 1 (`single`), the
  // others (-2) take the general path; -1: no free dof.
  std::vector<int> single(full_count);
  for (int i = 0; i < full_count; ++i) {
    const auto& t = to_free[i];
    single[i] = t.empty() ? -1 : (t.size() == 1 && t[0].second == 1.0) ? t[0].first : -2;
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(free_count, free_count);
  auto add_row = [&](int i, double v, int b, double cj) {
    const int a = single[i];
    if (a >= 0)
      R(a, b) += cj * v;
    else if (a == -2)
      for (const auto& [r, ci] : to_free[i]) R(r, b) += cj * (ci * v);
  };
  for (int j = 0; j < full_count; ++j) {
    const auto& cols = to_free[j];
    if (cols.empty()) continue;
    const double* Kj = K.col(j).data();
    for (const auto& [b, cj] : cols) {
      int i = 0;
      for (; i + 4 <= full_count; i += 4) {
        if (!any_nonzero4(Kj + i)) continue;
        for (int k = i; k < i + 4; ++k)
          if (Kj[k] != 0.0) add_row(k, Kj[k], b, cj);
      }
      for (; i < full_count; ++i)
        if (Kj[i] != 0.0) add_row(i, Kj[i], b, cj);
    }
  }
  return R;
}

}  // namespace rota::beam
