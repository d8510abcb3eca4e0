#pragma once
// Stability in forward flight by Floquet theory (docs/theory-forward-flight.md §8): the modal equations linearized
// about a periodic response y*(psi) with the trim held fixed, M dy'' + C dy' + K dy = 0, in
// first-order form x' = A(psi) x, x = (dy, dy'), A = [[0, I], [-M^-1 K, -M^-1 C]] (' = d/dpsi);
// the monodromy matrix Phi(2 pi) by RK4 on the matrix ODE over one period; the characteristic
// multipliers Lambda = eig(Phi) and exponents s = ln(Lambda) / (2 pi), per rev. The imaginary part
// is known only modulo 1: the integer is taken from the azimuth-averaged constant-coefficient
// system (at mu = 0 exactly the hover modal system) whose mode the Floquet eigenvector resembles.
#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "rota/flight/fourier_series.hpp"
#include "rota/flight/modal_blade.hpp"

namespace rota::flight {

struct FloquetOptions {
  // RK4 steps over one revolution. 0: automatic, h rho(A(0)) <= kStepPhase = 0.2 with rho the
  // spectral radius of the system at psi = 0 (the fastest mode, axial dofs included when the
  // basis has them), at least min_steps_per_rev: the fastest mode's exponent then carries a
  // relative error of about (h |s|)^4 / 120 = 1.3e-5, the slower ones far less.
  int steps_per_rev = 0;
  int min_steps_per_rev = 64;
  // Where A(psi) comes from. 0: the blade is linearized at every RK4 node (2 N evaluations with
  // derivatives, the reference). S > 0: at S uniform azimuths only, A between them by
  // trigonometric interpolation (exact for the harmonics of A below S / 2): the cost no longer
  // grows with the fastest mode, only with the bandwidth of the periodic coefficients.
  int coefficient_samples = 0;
  // Called after each linearization of the blade: (done, in all).
  std::function<void(int, int)> progress;
  // Threads for the coefficient samples (each on its own copy of the blade; the results do not
  // depend on it).
  int threads = 1;
};

struct FloquetExponent {
  std::complex<double> s;           // characteristic exponent per rev (Im: frequency per rev, >= 0)
  std::complex<double> multiplier;  // Lambda = exp(2 pi s)
  int shift = 0;                    // the integer j added to the principal Im ln(Lambda) / 2 pi
  double frequency_hz = 0.0;        // Im s Omega / 2 pi
  double damping_ratio = 0.0;       // -Re s / |s|
  std::string label;                // basis label of its averaged mode (averaged_mode_labels in floquet.cpp)
  int averaged_mode = -1;           // index in FloquetResult::averaged_eigenvalues it was matched to
  Eigen::VectorXcd vector;          // monodromy eigenvector (dy, dy') at psi = 0, unit 2-norm
  // false when |Lambda| is below what the monodromy matrix resolves (kMultiplierResolution of its
  // largest multiplier: a mode damped by more than ~5 per rev): Re s is then an upper bound
  bool resolved = true;
  // The hover rule (hover::Eigenvalue::unstable): Re s > 1e-7 |s|.
  bool unstable() const;
};

struct FloquetResult {
  std::vector<FloquetExponent> exponents;  // one of each complex pair (Im >= 0) and the real ones, least damped (largest Re s) first
  // The Liouville identity: the real part of the sum of all 2m exponents, ln|det Phi| / 2 pi
  // (free of the frequency ambiguity), equals the period average of trace A up to the RK4 error.
  double exponent_sum = 0.0;
  double mean_trace = 0.0;
  Eigen::MatrixXd monodromy;                 // Phi(2 pi), 2m x 2m
  Eigen::MatrixXd averaged_system;           // mean of A(psi) over the period
  Eigen::VectorXcd averaged_eigenvalues;     // its eigenvalues (all 2m)
  Eigen::MatrixXcd averaged_vectors;         // and eigenvectors (columns, unit 2-norm): an exponent's mode
                                             // shape for following it across a parameter sweep
  int steps_per_rev = 0;
  int evaluations = 0;                       // ModalBlade::evaluate calls (with derivatives)
  int coefficient_samples = 0;               // as in the options
  bool stable() const;
};

// The exponents about the periodic response (rows of `response`: the blade's modal coordinates).
// Throws std::invalid_argument when the response does not fit the basis, rota::ConvergenceError
// when the linearized system is not finite (a singular modal mass, a diverged response) or the
// eigenvalue solver fails.
FloquetResult floquet_stability(ModalBlade& blade, const Controls& controls, double mu,
                                const FourierSeries& response, const FloquetOptions& options = {});

// The steps the automatic rule takes for a first-order system matrix (for reports and tests).
int automatic_steps_per_rev(const Eigen::MatrixXd& A, const FloquetOptions& options = {});

}  // namespace rota::flight
