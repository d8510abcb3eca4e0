#pragma once
// Rotor hub loads by force summation (docs/theory-forward-flight.md §4): one blade's root loads over a revolution,
// turned into the nonrotating hub frame and summed over N_b identical blades at
// psi_k = psi + 2 pi (k - 1) / N_b; their mean and harmonics. Fixed hub frame: x aft (over the
// tail, psi = 0), y toward the advancing side (psi = 90 deg), z up along the shaft.
#include <Eigen/Dense>
#include <vector>

namespace rota::flight {

using Load6 = Eigen::Matrix<double, 6, 1>;  // Fx, Fy, Fz, Mx, My, Mz

struct HubLoadHarmonic {
  int harmonic = 0;  // per rev
  Load6 cosine = Load6::Zero(), sine = Load6::Zero();
  Load6 amplitude() const { return (cosine.array().square() + sine.array().square()).sqrt(); }
};

struct HubLoads {
  std::vector<double> azimuth;   // psi_i = 2 pi i / n
  std::vector<Load6> history;    // all blades, fixed frame, at each azimuth (N, N m)
  Load6 mean = Load6::Zero();
  std::vector<HubLoadHarmonic> harmonics;  // 1 .. max_harmonic
  int blades = 0;
  const HubLoadHarmonic& harmonic(int n) const { return harmonics.at(n - 1); }
};

// The rotating-frame components of a load (force or moment) at azimuth psi turned to the hub frame.
Eigen::Vector3d to_hub_frame(const Eigen::Vector3d& rotating, double psi);

// root[i]: one blade's root loads (rotating hub frame) at psi_i = 2 pi i / n; n must be a
// multiple of blades (throws std::invalid_argument otherwise).
HubLoads hub_loads(const std::vector<Load6>& root, int blades, int max_harmonic);

}  // namespace rota::flight
