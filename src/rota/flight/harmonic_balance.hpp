#pragma once
// Harmonic balance of the modal blade equations (docs/theory-forward-flight.md §6): the periodic response as a
// Fourier series with N_h harmonics, the equations sampled at n uniform azimuths and projected on
// the same harmonics (Galerkin in time, by the trapezoidal rule, exact for trigonometric
// polynomials of degree < n), with the exact Jacobian with respect to the harmonics from the
// modal derivatives; and the mean hub loads of N_b blades by force summation, with theirs.
#include <Eigen/Dense>
#include <vector>

#include "rota/flight/fourier_series.hpp"
#include "rota/flight/hub_loads.hpp"
#include "rota/flight/modal_blade.hpp"

namespace rota::flight {

struct HarmonicBalanceEvaluation {
  Eigen::VectorXd residual;           // harmonics of f: [f_0; f_1c; f_1s; ...], each of the m modes
  Load6 mean_hub = Load6::Zero();  // mean hub loads, fixed frame, all blades (N, N m)
  std::vector<Load6> root;     // one blade's root loads at each azimuth (rotating frame)
  Eigen::MatrixXd d_residual;         // d residual / d Y (with derivatives)
  Eigen::MatrixXd d_mean_hub;         // 6 x size(Y)
};

class HarmonicBalance {
 public:
  // azimuths: n uniform sampling points, a multiple of the blade count and more than 2 N_h + 1.
  // threads: for the blade evaluations at the azimuths (the results do not depend on it).
  HarmonicBalance(int modes, int harmonics, int azimuths, int blades, int threads = 1);
  int modes() const { return m_; }
  int harmonics() const { return nh_; }
  int azimuths() const { return n_; }
  int threads() const { return threads_; }
  int size() const { return m_ * (2 * nh_ + 1); }
  double azimuth(int i) const { return 2.0 * M_PI * i / n_; }

  // Y stacks the Fourier coefficients harmonic by harmonic: Y[h m + j] = coefficient h of mode j.
  FourierSeries series(const Eigen::VectorXd& Y) const;
  Eigen::VectorXd stacked(const FourierSeries& s) const;

  HarmonicBalanceEvaluation evaluate(ModalBlade& blade, const Controls& u, double mu,
                                     const Eigen::VectorXd& Y, bool derivatives) const;

 private:
  int m_, nh_, n_, blades_, threads_;
  Eigen::MatrixXd E_, E1_, E2_;  // n x (2 N_h + 1): basis functions and their psi-derivatives
};

// The size of the terms that cancel in the modal equations f = Phi^T R / Omega^2 at the blade's
// reference state: the loads at rest on the undeformed blade and the elastic forces' terms there,
// |R(0)| + product_terms(K(q_ref), q_ref), projected on |Phi|, largest coordinate (for round-off floors).
double modal_reference_terms(const ModalBlade& blade);

// The default number of azimuths: a multiple of the blade count, at least 4 N_h + 4 and 24.
int default_azimuths(int harmonics, int blades);

}  // namespace rota::flight
