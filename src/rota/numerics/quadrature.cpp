#include "rota/numerics/quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace rota::numerics {

const GaussRule& gauss_legendre(int n) {
  static const GaussRule rules[] = {
      {{0.0}, {2.0}},
      {{-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)}, {1.0, 1.0}},
      {{-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0}},
      {{-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526},
       {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538}},
      {{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640},
       {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
        0.2369268850561891}},
  };
  if (n < 1 || n > 5) throw std::invalid_argument("gauss_legendre: n must be 1..5");
  return rules[n - 1];
}

}  // namespace rota::numerics
