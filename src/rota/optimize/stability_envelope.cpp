#include "rota/optimize/stability_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rota::optimize {

double ks_envelope(const std::vector<double>& values, double rho) {
  if (values.empty()) throw std::invalid_argument("ks_envelope: no values");
  if (!(rho > 0.0)) throw std::invalid_argument("ks_envelope: rho must be positive");
  const double m = *std::max_element(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += std::exp(rho * (v - m));  // each term <= 1: no overflow
  return m + std::log(sum) / rho;
}

}  // namespace rota::optimize
