#include "rota/flight/hub_loads.hpp"

#include <cmath>
#include <stdexcept>

namespace rota::flight {

Eigen::Vector3d to_hub_frame(const Eigen::Vector3d& r, double psi) {
  // i_r = cos psi i_h + sin psi j_h, j_r = -sin psi i_h + cos psi j_h, k_r = k_h
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z()};
}

HubLoads hub_loads(const std::vector<Load6>& root, int blades, int max_harmonic) {
  const int n = int(root.size());
  if (blades < 1 || n % blades != 0)
    throw std::invalid_argument("hub loads: the azimuth samples must be a multiple of the number of blades");
  HubLoads h;
  h.blades = blades;
  // one blade's loads in the hub frame at each azimuth
  std::vector<Load6> fixed(n);
  for (int i = 0; i < n; ++i) {
    const double psi = 2.0 * M_PI * i / n;
    fixed[i] << to_hub_frame(root[i].head<3>(), psi), to_hub_frame(root[i].tail<3>(), psi);
  }
  // blade k at psi + 2 pi k / N_b has the state of the reference blade at that azimuth
  const int shift = n / blades;
  for (int i = 0; i < n; ++i) {
    Load6 sum = Load6::Zero();
    for (int k = 0; k < blades; ++k) sum += fixed[(i + k * shift) % n];
    h.azimuth.push_back(2.0 * M_PI * i / n);
    h.history.push_back(sum);
    h.mean += sum / n;
  }
  for (int m = 1; m <= max_harmonic; ++m) {
    HubLoadHarmonic hh;
    hh.harmonic = m;
    for (int i = 0; i < n; ++i) {
      hh.cosine += (2.0 / n) * std::cos(m * h.azimuth[i]) * h.history[i];
      hh.sine += (2.0 / n) * std::sin(m * h.azimuth[i]) * h.history[i];
    }
    h.harmonics.push_back(hh);
  }
  return h;
}

}  // namespace rota::flight
