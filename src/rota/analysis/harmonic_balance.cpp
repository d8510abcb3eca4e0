#include "rota/analysis/harmonic_balance.hpp"

#include <cmath>
#include <stdexcept>

namespace rota::analysis {

int default_azimuths(int harmonics, int blades) {
  const int need = std::max(24, 4 * harmonics + 4);
  return blades * ((need + blades - 1) / blades);
}

HarmonicBalance::HarmonicBalance(int modes, int harmonics, int azimuths, int blades)
    : m_(modes), nh_(harmonics), n_(azimuths), blades_(blades) {
  if (n_ <= 2 * nh_ + 1) throw std::invalid_argument("harmonic balance: too few azimuths for the harmonics");
  if (n_ % blades_ != 0) throw std::invalid_argument("harmonic balance: azimuths must be a multiple of the blades");
  const int nb = 2 * nh_ + 1;
  E_.resize(n_, nb), E1_.resize(n_, nb), E2_.resize(n_, nb);
  for (int i = 0; i < n_; ++i) {
    const double psi = azimuth(i);
    E_(i, 0) = 1.0, E1_(i, 0) = 0.0, E2_(i, 0) = 0.0;
    for (int h = 1; h <= nh_; ++h) {
      const double c = std::cos(h * psi), s = std::sin(h * psi);
      E_(i, 2 * h - 1) = c, E_(i, 2 * h) = s;
      E1_(i, 2 * h - 1) = -h * s, E1_(i, 2 * h) = h * c;
      E2_(i, 2 * h - 1) = -h * h * c, E2_(i, 2 * h) = -h * h * s;
    }
  }
}

rotor::FourierSeries HarmonicBalance::series(const Eigen::VectorXd& Y) const {
  rotor::FourierSeries s(m_, nh_);
  for (int h = 0; h < 2 * nh_ + 1; ++h) s.coefficients.col(h) = Y.segment(h * m_, m_);
  return s;
}

Eigen::VectorXd HarmonicBalance::stacked(const rotor::FourierSeries& s) const {
  Eigen::VectorXd Y(size());
  for (int h = 0; h < 2 * nh_ + 1; ++h) Y.segment(h * m_, m_) = s.coefficients.col(h);
  return Y;
}

HarmonicBalanceEvaluation HarmonicBalance::evaluate(rotor::ModalBlade& blade, const rotor::Controls& u, double mu,
                                                    const Eigen::VectorXd& Y, bool derivatives) const {
  const int nb = 2 * nh_ + 1, N = size();
  const Eigen::MatrixXd A = Eigen::Map<const Eigen::MatrixXd>(Y.data(), m_, nb);  // modes x harmonics
  HarmonicBalanceEvaluation out;
  out.residual = Eigen::VectorXd::Zero(N);
  out.root.resize(n_);
  if (derivatives) {
    out.d_residual = Eigen::MatrixXd::Zero(N, N);
    out.d_mean_hub = Eigen::MatrixXd::Zero(6, N);
  }
  // Galerkin weights: the mean, and twice the mean of cos/sin for the harmonics
  auto weight = [](int h) { return h == 0 ? 1.0 : 2.0; };
  for (int i = 0; i < n_; ++i) {
    const double psi = azimuth(i);
    const Eigen::VectorXd y = A * E_.row(i).transpose(), yp = A * E1_.row(i).transpose(),
                          ypp = A * E2_.row(i).transpose();
    const rotor::ModalEvaluation ev = blade.evaluate(u, mu, psi, y, yp, ypp, derivatives);
    out.root[i] = ev.root;
    // this blade's share of the mean hub load: N_b identical blades, the mean over the azimuth
    rotor::Load6 fixed;
    fixed << rotor::to_hub_frame(ev.root.head<3>(), psi), rotor::to_hub_frame(ev.root.tail<3>(), psi);
    out.mean_hub += double(blades_) / n_ * fixed;
    for (int h = 0; h < nb; ++h) out.residual.segment(h * m_, m_) += (weight(h) * E_(i, h) / n_) * ev.f;
    if (!derivatives) continue;
    const double c = std::cos(psi), s = std::sin(psi);
    Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
    T.block<3, 3>(0, 0) << c, -s, 0, s, c, 0, 0, 0, 1;
    T.block<3, 3>(3, 3) = T.block<3, 3>(0, 0);
    for (int k = 0; k < nb; ++k) {
      // d f_i / d Y_k = K E_ik + C E'_ik + M E''_ik
      const Eigen::MatrixXd D = ev.K * E_(i, k) + ev.C * E1_(i, k) + ev.M * E2_(i, k);
      for (int h = 0; h < nb; ++h)
        out.d_residual.block(h * m_, k * m_, m_, m_) += (weight(h) * E_(i, h) / n_) * D;
      const Eigen::MatrixXd Dr = ev.root_y * E_(i, k) + ev.root_yp * E1_(i, k) + ev.root_ypp * E2_(i, k);
      out.d_mean_hub.middleCols(k * m_, m_) += (double(blades_) / n_) * (T * Dr);
    }
  }
  return out;
}

}  // namespace rota::analysis
