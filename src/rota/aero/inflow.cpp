#include "rota/aero/inflow.hpp"

#include <cmath>

namespace rota::aero {

double momentum_inflow(double ct, double mu, double tan_alpha) {
  const double sgn = ct < 0 ? -1.0 : 1.0;
  double lam = sgn * std::sqrt(std::abs(ct) / 2.0) + mu * tan_alpha;
  if (mu == 0.0) return lam;
  for (int i = 0; i < 50; ++i) {
    const double s = std::sqrt(mu * mu + lam * lam);
    const double f = lam - mu * tan_alpha - ct / (2.0 * s);
    const double df = 1.0 + ct * lam / (2.0 * s * s * s);
    const double step = f / df;
    lam -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return lam;
}

InflowGradients drees_gradients(double mu, double lambda) {
  InflowGradients g;
  if (mu == 0.0) return g;
  const double chi = std::atan2(mu, lambda);
  g.kx = (4.0 / 3.0) * ((1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi));
  g.ky = -2.0 * mu;
  return g;
}

}  // namespace rota::aero
