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
#include <limits>
#include <string>
#include <vector>

#include "rota/flight/fourier_series.hpp"
#include "rota/flight/modal_blade.hpp"

namespace rota::flight {

// What to do when the monodromy fails its Liouville check (the sum of the exponents against the
// period mean of trace A, FloquetResult::liouville_error): the RK4 step was too long for the
// system, and the exponents are wrong.
enum class LiouvilleCheck {
  refine,  // double the steps until the check passes (up to 4x the automatic rule), else throw
  refuse,  // throw ConvergenceError at once
  report,  // record the error only (convergence studies of the RK4 monodromy itself)
};

// How the monodromy is integrated. RK4's step is bound by the fastest mode of the basis (stable
// for h rho <= 2.8, accurate for 0.2); a basis with a mode thousands of times faster than the
// rotor (a near-rigid blade's clamped lag at 4e4 per rev) asks millions of steps per rev. The
// fourth-order Magnus integrator, exp(Omega_k) per step, is exact on a constant A and keeps the
// fast modes' oscillation whatever h: its step follows the periodic coefficients only.
enum class MonodromyIntegrator {
  automatic,  // RK4 unless its automatic rule asks more than kMagnusAboveRk4Steps (then RK4 where Magnus fails)
  rk4,
  magnus,
};
inline constexpr int kMagnusAboveRk4Steps = 20000;

struct FloquetOptions {
  MonodromyIntegrator integrator = MonodromyIntegrator::automatic;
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
  LiouvilleCheck liouville = LiouvilleCheck::refine;
  // Called during the integration of the monodromy, about every 1 % of it: (steps done, in all).
  std::function<void(int, int)> integration_progress;
};

// Magnus steps per rev: at least kMagnusMinSteps, and 8 per coefficient sample (its A(psi) holds
// harmonics up to S / 2: 16 steps per period of the highest). The step is checked by halving: the
// real parts of the exponents at N and N / 2 steps, mode by mode, agree within kMagnusStepRelative
// of the largest |Re s| plus kMagnusStepAbsolute per rev, or the steps double (up to 4 times).
// The error being fourth order, what is left at N is about a fifteenth of that change.
inline constexpr int kMagnusMinSteps = 256;
inline constexpr double kMagnusStepRelative = 1e-3, kMagnusStepAbsolute = 1e-6;

// The Liouville check passes when |exponent_sum - mean_trace| <= kLiouvilleRelative x (the sum of
// |Re s| over all exponents, or |mean trace| if larger) + kLiouvilleAbsolute (per rev). At the
// automatic step the defect is ~1e-5 of that scale (RK4's (h |s|)^4 / 120 on the fastest mode);
// a step too long for the system (24 steps where the rule asks 400) is off by a factor of several.
inline constexpr double kLiouvilleRelative = 1e-3, kLiouvilleAbsolute = 1e-8;
// And the step must be within RK4's stability limit on the fastest mode of A(0): h rho <= 2.5
// (the limit on the imaginary axis is 2 sqrt 2).
inline constexpr double kRk4StablePhase = 2.5;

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
  double liouville_error = 0.0;      // |exponent_sum - mean_trace|; one-sided when a multiplier is unresolved
  double liouville_tolerance = 0.0;  // what the check allows (kLiouvilleRelative, kLiouvilleAbsolute)
  bool liouville_passed = true;
  int requested_steps_per_rev = 0;   // the steps asked (options or the automatic rule) when refined
  Eigen::MatrixXd monodromy;                 // Phi(2 pi), 2m x 2m
  Eigen::MatrixXd averaged_system;           // mean of A(psi) over the period
  Eigen::VectorXcd averaged_eigenvalues;     // its eigenvalues (all 2m)
  Eigen::MatrixXcd averaged_vectors;         // and eigenvectors (columns, unit 2-norm): an exponent's mode
                                             // shape for following it across a parameter sweep
  int steps_per_rev = 0;
  std::string integrator = "rk4";            // "rk4" or "magnus"
  std::string integrator_fallback;           // why RK4 ran where the automatic choice was Magnus
  // Magnus: the largest change of a mode's Re s from N / 2 to N steps, per rev (NaN for RK4)
  double step_change = std::numeric_limits<double>::quiet_NaN();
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
