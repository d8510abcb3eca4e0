#include "rota/flight/harmonic_balance.hpp"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "rota/flight/flight_parallel.hpp"
#include "rota/numerics/convergence.hpp"

namespace rota::flight {

double modal_reference_terms(const ModalBlade& blade) {
  const beam::BladeModel& m = blade.model();
  const Eigen::VectorXd& q_ref = blade.basis().q_ref;
  const Eigen::VectorXd t =
      m.static_residual(Eigen::VectorXd::Zero(m.dofs())).cwiseAbs() + numerics::product_terms(m.stiffness(q_ref), q_ref);
  return (blade.basis().shapes.cwiseAbs().transpose() * t).maxCoeff() / (blade.omega() * blade.omega());
}

int default_azimuths(int harmonics, int blades) {
  const int need = std::max(24, 4 * harmonics + 4);
  return blades * ((need + blades - 1) / blades);
}

HarmonicBalance::HarmonicBalance(int modes, int harmonics, int azimuths, int blades, int threads)
    : m_(modes), nh_(harmonics), n_(azimuths), blades_(blades), threads_(std::max(1, threads)) {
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

FourierSeries HarmonicBalance::series(const Eigen::VectorXd& Y) const {
  FourierSeries s(m_, nh_);
  for (int h = 0; h < 2 * nh_ + 1; ++h) s.coefficients.col(h) = Y.segment(h * m_, m_);
  return s;
}

Eigen::VectorXd HarmonicBalance::stacked(const FourierSeries& s) const {
  Eigen::VectorXd Y(size());
  for (int h = 0; h < 2 * nh_ + 1; ++h) Y.segment(h * m_, m_) = s.coefficients.col(h);
  return Y;
}

HarmonicBalanceEvaluation HarmonicBalance::evaluate(ModalBlade& blade, const Controls& u, double mu,
                                                    const Eigen::VectorXd& Y, bool derivatives) const {
  const int nb = 2 * nh_ + 1, N = size();
  const Eigen::MatrixXd A = Eigen::Map<const Eigen::MatrixXd>(Y.data(), m_, nb);  // modes x harmonics
  HarmonicBalanceEvaluation out;
  out.residual = Eigen::VectorXd::Zero(N);
  out.root.resize(n_);
  // the blade at the n azimuths (independent: on threads_ threads)
  std::vector<ModalEvaluation> evs(n_);
  parallel_blade_loop(blade, n_, threads_, [&](ModalBlade& b, int i) {
    const Eigen::VectorXd y = A * E_.row(i).transpose(), yp = A * E1_.row(i).transpose(),
                          ypp = A * E2_.row(i).transpose();
    evs[i] = b.evaluate(u, mu, azimuth(i), y, yp, ypp, derivatives);
  });
  // Galerkin weights: the mean, and twice the mean of cos/sin for the harmonics
  auto weight = [](int h) { return h == 0 ? 1.0 : 2.0; };
  for (int i = 0; i < n_; ++i) {
    const double psi = azimuth(i);
    const ModalEvaluation& ev = evs[i];
    out.root[i] = ev.root;
    // this blade's share of the mean hub load: N_b identical blades, the mean over the azimuth
    Load6 fixed;
    fixed << to_hub_frame(ev.root.head<3>(), psi), to_hub_frame(ev.root.tail<3>(), psi);
    out.mean_hub += double(blades_) / n_ * fixed;
    for (int h = 0; h < nb; ++h) out.residual.segment(h * m_, m_) += (weight(h) * E_(i, h) / n_) * ev.f;
  }
  if (!derivatives) return out;
  // d f_h / d Y_k = sum_i w_h E_ih / n (K_i E_ik + C_i E'_ik + M_i E''_ik): every block (h, k) a
  // combination of the 3n matrices K_i, C_i, M_i, all at once as one product of their columns
  // (m^2 x 3n) with the weights (3n x (2 N_h + 1)^2); the hub loads' likewise.
  const int mm = m_ * m_;
  Eigen::MatrixXd S(mm, 3 * n_), W(3 * n_, nb * nb), Sr(6 * m_, 3 * n_), Wr(3 * n_, nb);
  for (int i = 0; i < n_; ++i) {
    const ModalEvaluation& ev = evs[i];
    S.col(3 * i) = Eigen::Map<const Eigen::VectorXd>(ev.K.data(), mm);
    S.col(3 * i + 1) = Eigen::Map<const Eigen::VectorXd>(ev.C.data(), mm);
    S.col(3 * i + 2) = Eigen::Map<const Eigen::VectorXd>(ev.M.data(), mm);
    const double psi = azimuth(i), c = std::cos(psi), s = std::sin(psi);
    Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
    T.block<3, 3>(0, 0) << c, -s, 0, s, c, 0, 0, 0, 1;
    T.block<3, 3>(3, 3) = T.block<3, 3>(0, 0);
    const Eigen::MatrixXd Ty = T * ev.root_y, Typ = T * ev.root_yp, Typp = T * ev.root_ypp;
    Sr.col(3 * i) = Eigen::Map<const Eigen::VectorXd>(Ty.data(), 6 * m_);
    Sr.col(3 * i + 1) = Eigen::Map<const Eigen::VectorXd>(Typ.data(), 6 * m_);
    Sr.col(3 * i + 2) = Eigen::Map<const Eigen::VectorXd>(Typp.data(), 6 * m_);
    for (int k = 0; k < nb; ++k) {
      for (int h = 0; h < nb; ++h) {
        const double a = weight(h) * E_(i, h) / n_;
        W(3 * i, h * nb + k) = a * E_(i, k);
        W(3 * i + 1, h * nb + k) = a * E1_(i, k);
        W(3 * i + 2, h * nb + k) = a * E2_(i, k);
      }
      const double b = double(blades_) / n_;
      Wr(3 * i, k) = b * E_(i, k), Wr(3 * i + 1, k) = b * E1_(i, k), Wr(3 * i + 2, k) = b * E2_(i, k);
    }
  }
  const Eigen::MatrixXd B = S * W, Br = Sr * Wr;
  out.d_residual.resize(N, N);
  out.d_mean_hub.resize(6, N);
  for (int k = 0; k < nb; ++k) {
    for (int h = 0; h < nb; ++h)
      out.d_residual.block(h * m_, k * m_, m_, m_) = Eigen::Map<const Eigen::MatrixXd>(B.col(h * nb + k).data(), m_, m_);
    out.d_mean_hub.middleCols(k * m_, m_) = Eigen::Map<const Eigen::MatrixXd>(Br.col(k).data(), 6, m_);
  }
  return out;
}

}  // namespace rota::flight
