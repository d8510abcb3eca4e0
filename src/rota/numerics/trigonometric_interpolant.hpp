#pragma once
// The trigonometric interpolant of a periodic matrix function known at S uniform azimuths: the
// coefficients of the linearized blade between the few azimuths where they are computed (Floquet
// monodromy, the shooting Jacobian of time marching).
#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace rota::numerics {

// The trigonometric interpolant of S uniform samples A_s = A(2 pi s / S): the harmonics below S/2
// by the discrete Fourier transform, for even S the Nyquist cosine with half weight (the unique
// interpolant of lowest degree that is real and even in its samples' sense).
class TrigonometricInterpolant {
 public:
  explicit TrigonometricInterpolant(const std::vector<Eigen::MatrixXd>& samples) : S_(int(samples.size())) {
    const int K = S_ / 2;
    cos_.assign(K + 1, Eigen::MatrixXd::Zero(samples[0].rows(), samples[0].cols()));
    sin_ = cos_;
    for (int s = 0; s < S_; ++s) {
      const double psi = 2.0 * M_PI * s / S_;
      for (int k = 0; k <= K; ++k) {
        const double w = (k == 0 || 2 * k == S_) ? 1.0 / S_ : 2.0 / S_;
        cos_[k] += (w * std::cos(k * psi)) * samples[s];
        if (k > 0 && 2 * k != S_) sin_[k] += (w * std::sin(k * psi)) * samples[s];
      }
    }
  }
  Eigen::MatrixXd operator()(double psi) const {
    Eigen::MatrixXd A = cos_[0];
    for (std::size_t k = 1; k < cos_.size(); ++k) A += std::cos(k * psi) * cos_[k] + std::sin(k * psi) * sin_[k];
    return A;
  }
  const Eigen::MatrixXd& mean() const { return cos_[0]; }

 private:
  int S_;
  std::vector<Eigen::MatrixXd> cos_, sin_;
};

}  // namespace rota::numerics
