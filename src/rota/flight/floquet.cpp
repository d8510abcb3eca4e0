#include "rota/flight/floquet.hpp"

#include <fmt/format.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "rota/core/error.hpp"
#include "rota/flight/flight_parallel.hpp"
#include "rota/hover/aeroelastic_stability.hpp"
#include "rota/numerics/dense_eigen.hpp"
#include "rota/numerics/trigonometric_interpolant.hpp"

namespace rota::flight {
namespace {

// Automatic step: theta = h |lambda|_max, the phase the fastest mode of A(0) advances per RK4 step
// (the spectral radius: axial dofs in the basis count too). RK4's amplification P(z) = e^z
// (1 - z^5 / 120 + ...): at theta = 0.2 the fastest exponent is off by theta^4 / 120 = 1.3e-5 of
// itself (for a lightly damped mode mostly in frequency; |P(i theta)| = 1 - theta^6 / 144 puts
// omega theta^5 / 144 = 2.2e-6 omega per rev on its real part); slower modes far less.
constexpr double kStepPhase = 0.2;

// A(psi) = [[0, I], [-M^-1 K, -M^-1 C]] of the modal equations linearized about the response.
Eigen::MatrixXd system_matrix(ModalBlade& blade, const Controls& u, double mu, double psi,
                              const FourierSeries& y) {
  ModalEvaluation ev = blade.evaluate(u, mu, psi, y.value(psi), y.rate(psi), y.acceleration(psi), true);
  const int m = blade.basis().mode_count, na = blade.modes() - m;
  if (na > 0) {
    // The axial coordinates (their natural frequencies far above the modes', tens to hundreds per
    // rev) follow the modes quasi-statically: x_a = -K_aa^-1 K_ab x_b (docs/theory-forward-flight.md §3, substitution;
    // the hover `axial: substitution`), and the modal system is projected on that: T^T (.) T.
    const Eigen::MatrixXd Kaa = ev.K.bottomRightCorner(na, na), Kab = ev.K.bottomLeftCorner(na, m);
    Eigen::MatrixXd T(m + na, m);
    T.topRows(m).setIdentity();
    T.bottomRows(na) = -Kaa.partialPivLu().solve(Kab);
    ev.K = T.transpose() * ev.K * T;
    ev.C = T.transpose() * ev.C * T;
    ev.M = T.transpose() * ev.M * T;
  }
  // M = I + apparent mass + nonlinear inertia: well conditioned, partial pivoting suffices; a
  // singular or non-finite one shows up as non-finite entries below
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(ev.M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  A.topRightCorner(m, m).setIdentity();
  A.bottomLeftCorner(m, m) = -lu.solve(ev.K);
  A.bottomRightCorner(m, m) = -lu.solve(ev.C);
  if (!A.allFinite())
    throw ConvergenceError("floquet: the linearized blade is not finite at psi = " + std::to_string(psi) +
                           " rad (singular modal mass or a diverged response)");
  return A;
}

numerics::NonsymmetricEigen eigen(const Eigen::MatrixXd& A, const char* what) {
  try {
    return numerics::nonsymmetric_eigen(A);  // takes the BLAS lock itself
  } catch (const std::runtime_error& e) {
    throw ConvergenceError(std::string("floquet: the eigenvalue solver did not converge on the ") + what + ": " +
                           e.what());
  }
}

// How far a Floquet exponent is from an averaged mode k. Its eigenvector w in the averaged
// system's eigenvector basis, c = V^-1 w (at mu = 0 a unit vector: the identification is exact);
// the modes with a share of it (5 % of the largest |c_k| or more: strongly periodic systems mix
// them, and where two exponents compete for one mode the second takes its next) are candidates,
// at the distance from the principal exponent s0 in the complex plane with the frequency taken
// modulo 1 (the Floquet exponent is only known so), |Re| + |Im mod 1|: the periodic terms move an
// exponent a little from its averaged eigenvalue, not to another mode's. A tenth of the share the mode lacks is added: two modes whose frequencies coincide
// modulo 1 (1F at 1.11 and the conjugate of 2F at 2.89 per rev: a 4/rev combination) are told
// apart by the eigenvector. Infinite for the modes that are not candidates.
Eigen::VectorXd mode_distances(const Eigen::PartialPivLU<Eigen::MatrixXcd>& V, const Eigen::VectorXcd& values,
                               const Eigen::VectorXcd& w, std::complex<double> s0) {
  const Eigen::VectorXd c = V.solve(w).cwiseAbs();
  const double top = c.maxCoeff();
  if (!(top > 0.0) || !std::isfinite(top)) throw ConvergenceError("floquet: a monodromy eigenvector is not finite");
  Eigen::VectorXd d = Eigen::VectorXd::Constant(c.size(), std::numeric_limits<double>::infinity());
  for (int k = 0; k < int(c.size()); ++k) {
    if (!(c(k) >= 0.05 * top)) continue;
    const double di = values(k).imag() - s0.imag();
    d(k) = std::abs(values(k).real() - s0.real()) + std::abs(di - std::round(di)) + 0.1 * (1.0 - c(k) / top);
  }
  return d;
}

// The averaged mode of each exponent (rows of `distance`): the nearest, but each averaged mode
// (with its conjugate) taken by one complex exponent or two real ones (a pair locked at a
// multiple of 1/2 per rev), nearest pairs first; an exponent left without a free candidate takes
// its nearest.
std::vector<int> assign_modes(const std::vector<Eigen::VectorXd>& distance, const std::vector<bool>& real_exponent,
                              const Eigen::VectorXcd& values) {
  const int n = int(values.size());
  auto pair_of = [&](int k) {  // the index standing for k and its conjugate
    int best = k;
    for (int q = 0; q < n; ++q)
      if (std::abs(values(q) - std::conj(values(k))) <= 1e-8 * std::max(1.0, std::abs(values(k))) &&
          values(q).imag() > values(best).imag())
        best = q;
    return best;
  };
  struct Option {
    double d;
    int exponent, mode;
  };
  std::vector<Option> options;
  for (int e = 0; e < int(distance.size()); ++e)
    for (int k = 0; k < n; ++k)
      if (std::isfinite(distance[std::size_t(e)](k))) options.push_back({distance[std::size_t(e)](k), e, k});
  std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.d < b.d; });
  std::vector<int> out(distance.size(), -1), load(std::size_t(n), 0);
  for (const Option& o : options) {
    const int p = pair_of(o.mode), need = real_exponent[std::size_t(o.exponent)] ? 1 : 2;
    if (out[std::size_t(o.exponent)] >= 0 || load[std::size_t(p)] + need > 2) continue;
    out[std::size_t(o.exponent)] = o.mode;
    load[std::size_t(p)] += need;
  }
  for (std::size_t e = 0; e < out.size(); ++e)
    if (out[e] < 0) distance[e].minCoeff(&out[e]);
  return out;
}

// Labels of the averaged system's modes, one basis label per mode. A mode's claim to basis mode
// j: its eigenvector's |displacement| share of coordinate j (relative to its largest), times
// exp(-|Im s - omega_j| / omega_j), how near its frequency is to j's in vacuo. The labels go out
// greedily by the largest claim, each to one oscillating mode (a complex pair; its conjugate takes
// the same name) or to two real roots (an overdamped mode). So that every mode of the basis is named
// once even where the coupling makes one mode's eigenvector dominated by another's coordinate: at
// mu = 0.3 and 8 deg of collective the soft-in-plane lag mode carries as much flap as lag; the
// torsion mode of the composite blade is dominated, in mass-normalized coordinates, by the
// flapping its pitch drives.
std::vector<std::string> averaged_mode_labels(const numerics::NonsymmetricEigen& avg, const ModalBasis& basis) {
  const int n = int(avg.values.size()), m = basis.mode_count;
  struct Claim {
    double score;
    int mode, coordinate;
  };
  std::vector<Claim> claims;
  for (int k = 0; k < n; ++k) {
    if (avg.values(k).imag() < 0.0) continue;  // named with its conjugate below
    const Eigen::VectorXd a = avg.vectors.col(k).head(m).cwiseAbs();
    const double top = a.maxCoeff();
    for (int j = 0; j < m; ++j) {
      const double w = std::max(basis.frequency_per_rev(j), 1e-3);
      const double near = std::exp(-std::abs(avg.values(k).imag() - w) / w);
      claims.push_back({top > 0.0 ? a(j) / top * near : 0.0, k, j});
    }
  }
  std::stable_sort(claims.begin(), claims.end(), [](const Claim& a, const Claim& b) { return a.score > b.score; });
  std::vector<std::string> out(n);
  std::vector<int> used(m, 0);  // eigenvalues named after each basis mode: at most 2
  for (const Claim& c : claims) {
    const int slots = avg.values(c.mode).imag() > 0.0 ? 2 : 1;
    if (!out[c.mode].empty() || used[c.coordinate] + slots > 2) continue;
    out[c.mode] = c.coordinate < int(basis.labels.size()) ? basis.labels[c.coordinate] : std::to_string(c.coordinate + 1);
    used[c.coordinate] += slots;
  }
  for (int k = 0; k < n; ++k) {
    if (!out[k].empty()) continue;
    // a conjugate: its partner's name; a mode left over (more real roots than slots): the
    // dominant coordinate's
    int partner = -1;
    for (int q = 0; q < n; ++q)
      if (!out[q].empty() && (partner < 0 || std::abs(avg.values(q) - std::conj(avg.values(k))) <
                                                 std::abs(avg.values(partner) - std::conj(avg.values(k)))))
        partner = q;
    Eigen::Index dominant;
    avg.vectors.col(k).head(m).cwiseAbs().maxCoeff(&dominant);
    const bool conjugate = partner >= 0 && std::abs(avg.values(partner) - std::conj(avg.values(k))) <=
                                               1e-8 * std::max(1.0, std::abs(avg.values(k)));
    out[k] = conjugate ? out[partner] : basis.labels.at(std::size_t(dominant));
  }
  return out;
}

}  // namespace

bool FloquetExponent::unstable() const { return s.real() > hover::Eigenvalue::kNeutralRelative * std::abs(s); }

bool FloquetResult::stable() const {
  return std::none_of(exponents.begin(), exponents.end(), [](const FloquetExponent& e) { return e.unstable(); });
}

int automatic_steps_per_rev(const Eigen::MatrixXd& A, const FloquetOptions& o) {
  const double rho = eigen(A, "system at psi = 0").values.cwiseAbs().maxCoeff();
  const int n = int(std::ceil(2.0 * M_PI * rho / kStepPhase));
  return std::max(o.min_steps_per_rev, 4 * ((n + 3) / 4));
}

namespace {

// One revolution of RK4 on Phi' = A(psi) Phi from Phi(0) = I, A(psi) from `system`, which is
// asked once for each node: psi_k, psi_k + h/2 (both middle stages), psi_k+1 (the next start;
// A(2 pi) = A(0) is `start`). Returns Phi(2 pi); `sum` gets the sum of A over the 2N uniform nodes.
template <typename System>
Eigen::MatrixXd rk4_monodromy(int N, const Eigen::MatrixXd& start, System&& system, Eigen::MatrixXd& sum) {
  const int n = int(start.rows());
  const double h = 2.0 * M_PI / N;
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(n, n), A0 = start;
  sum = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < N; ++k) {
    const double psi = k * h;
    const Eigen::MatrixXd Am = system(psi + 0.5 * h);
    Eigen::MatrixXd A1 = k + 1 < N ? system(psi + h) : start;
    const Eigen::MatrixXd k1 = A0 * Phi;
    const Eigen::MatrixXd k2 = Am * (Phi + 0.5 * h * k1);
    const Eigen::MatrixXd k3 = Am * (Phi + 0.5 * h * k2);
    const Eigen::MatrixXd k4 = A1 * (Phi + h * k3);
    Phi += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    sum += A0 + Am;
    A0 = std::move(A1);
  }
  return Phi;
}

// One revolution of the fourth-order commutator-free Magnus integrator (Blanes & Moan 2006) on
// Phi' = A(psi) Phi: per step Phi <- exp(h (a2 A1 + a1 A2)) exp(h (a1 A1 + a2 A2)) Phi, with A at
// the two Gauss-Legendre nodes psi_k + (1/2 -+ sqrt(3)/6) h and a1,2 = 1/4 +- sqrt(3)/6; by the
// Baker-Campbell-Hausdorff formula the product is the fourth-order Magnus exp(h/2 (A1 + A2) +
// sqrt(3)/12 h^2 [A2, A1]) up to O(h^5). Without the commutator itself: on a fast mode (h |s| >> 1)
// that term is no longer small, and its exponential grows without bound, where each factor here
// is the exponential of a system matrix of the blade, bounded. Exact on a constant A (the fast
// modes keep their phase at any h |s|); det = exp(h/2 tr(A1 + A2)), so the Liouville identity
// holds to the Gauss quadrature of the trace. `sum` gets the sum of A over the 2N nodes.
// The steps run in the real eigenvector coordinates of A(0): z = P^-1 x, P's columns the real and
// imaginary parts of A(0)'s eigenvectors (each vector of unit norm), so that A(0) becomes block diagonal with
// normal 2 x 2 blocks [[a, b], [-b, a]]. In (dy, dy') a fast mode's block is [[0, 1], [-w^2, -c]]
// and its inertial coupling puts m_ij w_j^2 in the slow rows: on a blade 1e8 times stiffer than
// m Omega^2 R^4 (w ~ 1e6 per rev) entries of 1e13 against eigenvalues of 1e6, so far from normal
// that the scaling and squaring of exp(Omega) overflows. Where A(0)'s eigenvectors are (nearly)
// dependent (a defective eigenvalue) the steps run in x itself.
Eigen::MatrixXd eigenvector_coordinates(const Eigen::MatrixXd& A) {
  const int n = int(A.rows());
  const numerics::NonsymmetricEigen es = eigen(A, "system at psi = 0");
  Eigen::MatrixXd P(n, n);
  for (int i = 0; i < n; ++i) {
    const std::complex<double> l = es.values(i);
    if (l.imag() > 0.0 && i + 1 < n) {  // LAPACK returns a pair together, Im > 0 first
      // both parts of one vector scaled alike: only then is the block [[a, b], [-b, a]]
      const Eigen::VectorXcd v = es.vectors.col(i).normalized();
      P.col(i) = v.real();
      P.col(i + 1) = v.imag();
      ++i;
    } else {
      P.col(i) = es.vectors.col(i).real().normalized();
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
  const Eigen::VectorXd d = qr.matrixR().diagonal().cwiseAbs();
  if (!P.allFinite() || !(d.minCoeff() > 1e-10 * d.maxCoeff())) return Eigen::MatrixXd::Identity(n, n);
  return P;
}

template <typename System>
Eigen::MatrixXd magnus_monodromy(int N, const Eigen::MatrixXd& start, System&& system, Eigen::MatrixXd& sum,
                                 const std::function<void(int, int)>& progress) {
  const int n = int(start.rows());
  const Eigen::MatrixXd P = eigenvector_coordinates(start);
  const Eigen::PartialPivLU<Eigen::MatrixXd> Plu(P);
  auto transformed = [&](const Eigen::MatrixXd& A) { return Eigen::MatrixXd(Plu.solve(A * P)); };
  const double h = 2.0 * M_PI / N, c = std::sqrt(3.0) / 6.0, a1 = 0.25 + c, a2 = 0.25 - c;
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(n, n);
  sum = Eigen::MatrixXd::Zero(n, n);
  const int every = std::max(1, N / 100);
  for (int k = 0; k < N; ++k) {
    const double psi = k * h;
    const Eigen::MatrixXd A1 = system(psi + (0.5 - c) * h), A2 = system(psi + (0.5 + c) * h);
    sum += A1 + A2;
    const Eigen::MatrixXd S1 = transformed(A1), S2 = transformed(A2);
    const Eigen::MatrixXd first = (h * (a1 * S1 + a2 * S2)).exp(), second = (h * (a2 * S1 + a1 * S2)).exp();
    Phi = second * (first * Phi);
    if (!Phi.allFinite())
      throw ConvergenceError(fmt::format("floquet: the Magnus monodromy overflows at step {} of {}: the periodic "
                                         "coefficients of the fast modes vary too much over its step", k + 1, N));
    if (progress && ((k + 1) % every == 0 || k + 1 == N)) progress(k + 1, N);
  }
  // back to x: P Phi P^-1
  return Eigen::MatrixXd(P * Phi * Plu.inverse());
}

// How far the real parts of two monodromies' exponents are apart, mode by mode (the exponents of
// one averaged mode: the largest real part among them), and in the largest real part overall (what
// the stability verdict reads, and all that is compared where a mode is in one set only: a pair
// locking in between the two step counts).
double real_part_change(const FloquetResult& a, const FloquetResult& b) {
  auto by_mode = [](const FloquetResult& r) {
    std::vector<std::pair<int, double>> top;
    for (const FloquetExponent& e : r.exponents) {
      auto it = std::find_if(top.begin(), top.end(), [&](const auto& t) { return t.first == e.averaged_mode; });
      if (it == top.end()) top.push_back({e.averaged_mode, e.s.real()});
      else it->second = std::max(it->second, e.s.real());
    }
    return top;
  };
  const auto ta = by_mode(a), tb = by_mode(b);
  double change = std::abs(a.exponents.front().s.real() - b.exponents.front().s.real());
  for (const auto& [mode, re] : ta)
    for (const auto& [other, re_b] : tb)
      if (mode == other) change = std::max(change, std::abs(re - re_b));
  return change;
}

}  // namespace

namespace {

// The exponents of the monodromy Phi (N steps) and their modes, labels and the Liouville check.
FloquetResult exponents_of(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& averaged_system, int N,
                           double spectral_radius, const ModalBlade& blade) {
  const int m = blade.basis().mode_count;
  FloquetResult out;
  out.steps_per_rev = N;
  out.averaged_system = averaged_system;
  if (!Phi.allFinite()) throw ConvergenceError("floquet: the monodromy matrix is not finite");
  out.monodromy = Phi;
  out.mean_trace = out.averaged_system.trace();
  const int n = 2 * m;

  const numerics::NonsymmetricEigen floq = eigen(Phi, "monodromy matrix");
  const numerics::NonsymmetricEigen avg = eigen(out.averaged_system, "averaged system");
  out.averaged_eigenvalues = avg.values;
  out.averaged_vectors = avg.vectors;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> V(avg.vectors);
  const std::vector<std::string> labels = averaged_mode_labels(avg, blade.basis());
  const double Om = blade.omega();

  // A multiplier far below the largest is lost in the round-off of Phi (~1e-16 |Phi|, amplified by
  // the conditioning of the eigenproblem): it is reported at this floor, as a bound.
  constexpr double kMultiplierResolution = 1e-13;
  const double floor = kMultiplierResolution * floq.values.cwiseAbs().maxCoeff();
  out.exponent_sum = 0.0;
  std::vector<Eigen::VectorXd> distance;
  std::vector<bool> real_exponent;
  for (int i = 0; i < n; ++i) {
    std::complex<double> L = floq.values(i);
    if (!std::isfinite(std::abs(L))) throw ConvergenceError("floquet: a characteristic multiplier is not finite");
    const bool resolved = std::abs(L) >= floor;
    if (!resolved) L = std::abs(L) > 0.0 ? L * (floor / std::abs(L)) : std::complex<double>(floor, 0.0);
    out.exponent_sum += std::log(std::abs(L)) / (2.0 * M_PI);
    // one of each conjugate pair (LAPACK returns the pairs exactly conjugate), every real one
    if (L.imag() < 0.0) continue;
    FloquetExponent e;
    e.multiplier = L;
    e.resolved = resolved;
    e.s = std::log(L) / (2.0 * M_PI);  // principal for now: Im in (-1/2, 1/2]
    e.vector = floq.vectors.col(i);
    distance.push_back(mode_distances(V, avg.values, e.vector, e.s));
    real_exponent.push_back(L.imag() == 0.0);
    out.exponents.push_back(std::move(e));
  }
  const std::vector<int> modes = assign_modes(distance, real_exponent, avg.values);
  for (std::size_t k = 0; k < out.exponents.size(); ++k) {
    FloquetExponent& e = out.exponents[k];
    const std::complex<double> s0 = e.s;
    e.averaged_mode = modes[k];
    e.shift = int(std::lround(avg.values(e.averaged_mode).imag() - s0.imag()));
    e.s = s0 + std::complex<double>(0.0, e.shift);
    if (e.s.imag() < 0.0) {  // the conjugate multiplier's exponent is the one with Im >= 0
      e.s = std::conj(e.s), e.multiplier = std::conj(e.multiplier), e.vector = e.vector.conjugate();
      // relative to the principal logarithm of the multiplier reported (a negative real one: +1/2)
      e.shift = int(std::lround(e.s.imag() - std::arg(e.multiplier) / (2.0 * M_PI)));
    }
    e.frequency_hz = e.s.imag() * Om / (2.0 * M_PI);
    e.damping_ratio = std::abs(e.s) > 0.0 ? -e.s.real() / std::abs(e.s) : 0.0;
    e.label = labels[e.averaged_mode];
  }
  std::sort(out.exponents.begin(), out.exponents.end(), [](const FloquetExponent& a, const FloquetExponent& b) {
    return a.s.real() != b.s.real() ? a.s.real() > b.s.real() : a.s.imag() < b.s.imag();
  });
  // Liouville: the sum of all exponents is the mean trace. A multiplier reported at the resolution
  // floor raises the sum, so then only a sum below the trace is a contradiction.
  double scale = std::abs(out.mean_trace);
  double magnitudes = 0.0;
  for (const FloquetExponent& e : out.exponents) magnitudes += (e.s.imag() > 0.0 ? 2.0 : 1.0) * std::abs(e.s.real());
  scale = std::max(scale, magnitudes);
  const bool all_resolved =
      std::all_of(out.exponents.begin(), out.exponents.end(), [](const FloquetExponent& e) { return e.resolved; });
  const double defect = out.exponent_sum - out.mean_trace;
  out.liouville_error = all_resolved ? std::abs(defect) : std::max(0.0, -defect);
  out.liouville_tolerance = kLiouvilleRelative * scale + kLiouvilleAbsolute;
  // Beyond RK4's stability limit for the fastest mode the monodromy can grow spuriously while the
  // multipliers it swamps are unresolved (the one-sided check then sees nothing): not accepted.
  const bool stable_step = 2.0 * M_PI / N * spectral_radius <= kRk4StablePhase;
  out.liouville_passed = stable_step && out.liouville_error <= out.liouville_tolerance;
  return out;
}

}  // namespace



namespace {

// The monodromy by the Magnus integrator, its steps checked by halving (kMagnusStepRelative).
FloquetResult magnus_stability(ModalBlade& blade, const Controls& u, double mu, const FourierSeries& y,
                               const FloquetOptions& o, const Eigen::MatrixXd& A_start,
                               const std::optional<numerics::TrigonometricInterpolant>& A, int& evaluations) {
  int N = o.steps_per_rev > 0 ? o.steps_per_rev : std::max(kMagnusMinSteps, 8 * o.coefficient_samples);
  N = 2 * ((N + 1) / 2);
  auto monodromy = [&](int steps) {
    Eigen::MatrixXd sum;
    Eigen::MatrixXd Phi;
    if (A) {
      Phi = magnus_monodromy(steps, A_start, *A, sum, o.integration_progress);
    } else {
      int here = 1;
      Phi = magnus_monodromy(steps, A_start, [&](double psi) {
        Eigen::MatrixXd An = system_matrix(blade, u, mu, psi, y);
        ++evaluations;
        if (o.progress) o.progress(++here, 2 * steps + 1);
        return An;
      }, sum, o.integration_progress);
    }
    // the period average: the interpolant's own mean, or the Gauss nodes' (the trace identity
    // holds for the quadrature the integrator uses)
    FloquetResult r = exponents_of(Phi, A ? A->mean() : Eigen::MatrixXd(sum / (2.0 * steps)), steps, 0.0, blade);
    r.integrator = "magnus";
    r.coefficient_samples = o.coefficient_samples;
    return r;
  };
  FloquetResult coarse = monodromy(N / 2);
  for (int doublings = 0;; ++doublings) {
    FloquetResult fine = monodromy(N);
    double scale = 0.0;
    for (const FloquetExponent& e : fine.exponents) scale = std::max(scale, std::abs(e.s.real()));
    fine.step_change = real_part_change(fine, coarse);
    fine.evaluations = evaluations;
    const bool passed = fine.step_change <= kMagnusStepRelative * scale + kMagnusStepAbsolute;
    if (passed || o.liouville == LiouvilleCheck::report) return fine;
    if (o.liouville == LiouvilleCheck::refuse || doublings == 4)
      throw ConvergenceError(fmt::format(
          "floquet: the Magnus monodromy does not settle: the largest real part changes by {:.3g} per rev "
          "between {} and {} steps per rev (allowed {:.2g}). Check the basis and the response for a diverged or "
          "non-smooth state, or raise solution.floquet_samples.",
          fine.step_change, N / 2, N, kMagnusStepRelative * scale + kMagnusStepAbsolute));
    coarse = std::move(fine);
    N *= 2;
  }
}

}  // namespace

FloquetResult floquet_stability(ModalBlade& blade, const Controls& u, double mu,
                                const FourierSeries& y, const FloquetOptions& o) {
  if (y.components() != blade.modes())
    throw std::invalid_argument("floquet: the response has " + std::to_string(y.components()) +
                                " components, the basis " + std::to_string(blade.modes()) + " coordinates");
  if (o.coefficient_samples < 0 || (o.coefficient_samples > 0 && o.coefficient_samples < 3))
    throw std::invalid_argument("floquet: coefficient_samples must be 0 or at least 3");
  const Eigen::MatrixXd A_start = system_matrix(blade, u, mu, 0.0, y);
  int evaluations = 1;
  const double rho = eigen(A_start, "system at psi = 0").values.cwiseAbs().maxCoeff();
  const int automatic = automatic_steps_per_rev(A_start, o);
  const int requested = o.steps_per_rev > 0 ? o.steps_per_rev : automatic;
  std::optional<numerics::TrigonometricInterpolant> A;  // A(psi) between the samples
  if (o.coefficient_samples > 0) {
    const int S = o.coefficient_samples;
    std::vector<Eigen::MatrixXd> samples(S);
    samples[0] = A_start;
    // the samples are independent: on o.threads threads (each its own copy of the blade)
    std::mutex progress_lock;
    int done = 1;
    parallel_blade_loop(blade, S - 1, o.threads, [&](ModalBlade& b, int k) {
      const int s = k + 1;
      samples[s] = system_matrix(b, u, mu, 2.0 * M_PI * s / S, y);
      const std::lock_guard<std::mutex> lock(progress_lock);
      ++evaluations;
      if (o.progress) o.progress(++done, S);
    });
    A.emplace(samples);
  }
  const bool magnus = o.integrator == MonodromyIntegrator::magnus ||
                      (o.integrator == MonodromyIntegrator::automatic && o.steps_per_rev <= 0 &&
                       automatic > kMagnusAboveRk4Steps);
  std::string fallback;
  if (magnus) {
    if (o.integrator == MonodromyIntegrator::magnus) return magnus_stability(blade, u, mu, y, o, A_start, A, evaluations);
    // chosen automatically: where it fails (a basis whose fast modes' coefficients vary strongly
    // over its step, e.g. 60 modes of a 10-element blade), RK4 as before
    try {
      return magnus_stability(blade, u, mu, y, o, A_start, A, evaluations);
    } catch (const ConvergenceError& e) {
      fallback = e.what();
    }
  }
  for (int N = requested;; N *= 2) {
    Eigen::MatrixXd Phi, sum, averaged;
    if (!A) {
      // the blade linearized at every node: 2N azimuths
      int here = 1;
      Phi = rk4_monodromy(N, A_start, [&](double psi) {
        Eigen::MatrixXd An = system_matrix(blade, u, mu, psi, y);
        ++evaluations;
        if (o.progress) o.progress(++here, 2 * N);
        return An;
      }, sum);
      // the period average by the trapezoidal rule on the 2N uniform nodes: spectrally accurate for
      // the smooth periodic A (exact for its harmonics below 2N)
      averaged = sum / (2.0 * N);
    } else {
      int step = 0;
      const int every = std::max(1, N / 100);
      Phi = rk4_monodromy(N, A_start, [&](double psi) {
        // asked twice per step (the middle and the end)
        if (o.integration_progress && (++step % (2 * every) == 0 || step == 2 * N - 1))
          o.integration_progress(std::min(N, (step + 1) / 2), N);
        return (*A)(psi);
      }, sum);
      averaged = A->mean();  // the interpolant's mean: the trace identity holds for it
    }
    FloquetResult out = exponents_of(Phi, averaged, N, rho, blade);
    out.evaluations = evaluations;
    out.coefficient_samples = o.coefficient_samples;
    if (N != requested) out.requested_steps_per_rev = requested;
    out.integrator_fallback = fallback;
    if (out.liouville_passed || o.liouville == LiouvilleCheck::report) return out;
    const int limit = 4 * std::max(automatic, requested);
    if (o.liouville == LiouvilleCheck::refuse || 2 * N > limit)
      throw ConvergenceError(fmt::format(
          "floquet: the monodromy fails its Liouville check at {} RK4 steps per rev (sum of the exponents {:.6g} "
          "against the mean trace {:.6g} per rev, allowed {:.2g}): its exponents would be wrong. {}",
          N, out.exponent_sum, out.mean_trace, out.liouville_tolerance,
          o.liouville == LiouvilleCheck::refuse
              ? fmt::format("Leave solution.floquet_steps at 0 (the automatic rule asks {}).", automatic)
              : "The steps were doubled to 4 times the automatic rule; check the basis and the response for a "
                "diverged or non-smooth state."));
  }
}

}  // namespace rota::flight
