#include "rota/numerics/mode_tracking.hpp"

#include <algorithm>
#include <cmath>

namespace rota::numerics {

double complex_mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double aa = a.squaredNorm(), bb = b.squaredNorm();
  if (!(aa > 0) || !(bb > 0)) return 0.0;
  return std::norm(a.dot(b)) / (aa * bb);  // dot() conjugates its left operand: a^H b
}

std::vector<int> assign_by_correlation(const Eigen::MatrixXd& correlation) {
  struct Pair {
    double value;
    int row, col;
  };
  std::vector<Pair> pairs;
  for (int r = 0; r < correlation.rows(); ++r) {
    for (int c = 0; c < correlation.cols(); ++c) {
      if (!std::isnan(correlation(r, c))) pairs.push_back({correlation(r, c), r, c});
    }
  }
  // stable: equal correlations keep row-major order, so the result never depends on the sort
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.value > b.value; });
  std::vector<int> assigned(std::size_t(correlation.rows()), -1);
  std::vector<bool> taken(std::size_t(correlation.cols()), false);
  for (const Pair& p : pairs) {
    if (assigned[std::size_t(p.row)] < 0 && !taken[std::size_t(p.col)]) {
      assigned[std::size_t(p.row)] = p.col;
      taken[std::size_t(p.col)] = true;
    }
  }
  return assigned;
}

}  // namespace rota::numerics
