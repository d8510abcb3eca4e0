#pragma once
// Gauss-Legendre quadrature on [-1, 1].
#include <vector>

namespace rota::numerics {

struct GaussRule {
  std::vector<double> points;
  std::vector<double> weights;
};

// n-point rule, exact for polynomials of degree 2n-1 (n = 1..5).
const GaussRule& gauss_legendre(int n);

}  // namespace rota::numerics
