#pragma once
// A periodic response in azimuth as a Fourier series (docs/theory-forward-flight.md §6):
// y(psi) = a_0 + sum_{n=1}^{N_h} (a_nc cos n psi + a_ns sin n psi), with its psi-derivatives.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace rota::flight {

struct FourierSeries {
  // rows: components (modes); columns: [a_0, a_1c, a_1s, a_2c, a_2s, ...]
  Eigen::MatrixXd coefficients;

  FourierSeries() = default;
  FourierSeries(int components, int harmonics) : coefficients(Eigen::MatrixXd::Zero(components, 2 * harmonics + 1)) {}
  int harmonics() const { return int(coefficients.cols() - 1) / 2; }
  int components() const { return int(coefficients.rows()); }

  // The d-th psi-derivative (d = 0, 1, 2) at psi.
  Eigen::VectorXd derivative(double psi, int d) const {
    Eigen::VectorXd y = d == 0 ? Eigen::VectorXd(coefficients.col(0)) : Eigen::VectorXd::Zero(components());
    for (int n = 1; n <= harmonics(); ++n) {
      const double c = std::cos(n * psi), s = std::sin(n * psi), nd = std::pow(double(n), d);
      // d/dpsi (cos, sin) = n (-sin, cos); twice: -n^2 (cos, sin)
      double wc, ws;
      if (d == 0) wc = c, ws = s;
      else if (d == 1) wc = -s * nd, ws = c * nd;
      else wc = -c * nd, ws = -s * nd;
      y += wc * coefficients.col(2 * n - 1) + ws * coefficients.col(2 * n);
    }
    return y;
  }
  Eigen::VectorXd value(double psi) const { return derivative(psi, 0); }
  Eigen::VectorXd rate(double psi) const { return derivative(psi, 1); }
  Eigen::VectorXd acceleration(double psi) const { return derivative(psi, 2); }

  // The least-squares (for n > 2 N_h + 1 uniform samples: exact discrete) series of samples
  // x_i at psi_i = 2 pi i / n.
  static FourierSeries fit(const std::vector<Eigen::VectorXd>& samples, int harmonics) {
    const int n = int(samples.size());
    FourierSeries f(int(samples.front().size()), harmonics);
    for (int i = 0; i < n; ++i) {
      const double psi = 2.0 * M_PI * i / n;
      f.coefficients.col(0) += samples[i] / n;
      for (int h = 1; h <= harmonics; ++h) {
        f.coefficients.col(2 * h - 1) += (2.0 / n) * std::cos(h * psi) * samples[i];
        f.coefficients.col(2 * h) += (2.0 / n) * std::sin(h * psi) * samples[i];
      }
    }
    return f;
  }
};

}  // namespace rota::flight
