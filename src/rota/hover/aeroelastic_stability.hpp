#pragma once
// Linearized aeroelastic stability about an equilibrium (docs/theory-hover.md §5; docs/theory-forward-flight.md §3): the
// blade equations with their airloads linearized there, M x'' + C x' + K x = 0 (K, C, M exact from
// automatic differentiation, aerodynamic derivatives included), solved as an eigenproblem on the
// full finite-element system or on a basis of rotating modes, with the axial dofs kept or
// substituted by their quasi-static solution. The full system's eigenvalues come from a dense
// solve of all of them or, for the lowest ones only, from shift-invert Arnoldi (docs/theory-hover.md).
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "rota/beam/blade_model.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::hover {

enum class StabilityMethod { full, modal };
// The eigensolver of the full system: every eigenvalue (LAPACK dgeev on the first-order matrix), or
// the lowest ones by shift-invert Arnoldi (Spectra) on the quadratic pencil; automatic: Arnoldi
// above kArnoldiDofs dynamic dofs, where the dense solve's cost (n^3) dominates the analysis.
enum class EigenSolver { automatic, dense, arnoldi };
constexpr int kArnoldiDofs = 60;

enum class AxialTreatment {
  kept,          // the axial dofs are dynamic dofs like the others
  substitution,  // quasi-static: eliminated by static condensation (Guyan), x_a = -K_aa^-1 K_ab x_b
};

struct StabilityOptions {
  StabilityMethod method = StabilityMethod::full;
  int modes = 6;              // modal: rotating modes in the basis (lowest frequencies)
  AxialTreatment axial = AxialTreatment::kept;
  int axial_modes = 0;        // modal: axial modes added to the basis ("axial mode used")
  double structural_damping = 0.0;  // modal: viscous damping, fraction of critical, every mode
  EigenSolver solver = EigenSolver::automatic;  // full only: the modal eigenproblem is small, always dense
  // Arnoldi: the eigenvalues returned (one of each complex pair, lowest |s| first), at least the
  // lowest `eigenvalues` and every one with |s| <= max_frequency [per rev]; both 0: every one up
  // to 1.25 times the |s| of the 6th lowest mode (a complex pair or two real eigenvalues: a little
  // above the default modal basis's modes)
  int eigenvalues = 0;
  double max_frequency = 0.0;
  int arnoldi_restarts = 300;  // restarts of the implicitly restarted Arnoldi before the dense fallback
};

struct Eigenvalue {
  std::complex<double> s;     // per rev (divided by Omega)
  double frequency_hz = 0.0;  // |Im s| Omega / 2 pi
  double damping_ratio = 0.0; // -Re s / |s|
  std::string label;          // "1L", "1F", "1T", ... by kinetic-energy participation
  structure::Participation participation;
  Eigen::VectorXcd shape;     // blade dofs (free), largest dof real
  // Re s > 1e-7 |s|. Smaller real parts are within the eigensolver's round-off: the shear modes
  // of a full model, at 1e5 per rev, come out with real parts of either sign up to ~5e-8 |s|,
  // while the low modes are accurate to ~1e-9 |s| (the full and modal solutions agree to that).
  bool unstable() const { return s.real() > kNeutralRelative * std::abs(s); }
  static constexpr double kNeutralRelative = 1e-7;
};

struct StabilityResult {
  std::vector<Eigenvalue> eigenvalues;  // one of each complex pair (Im >= 0), by |s|
  std::string method;                    // "full" or "modal"
  int basis = 0;                         // dofs or modes of the eigenproblem
  std::string solver;                    // "dense" or "arnoldi"
  // Arnoldi: every eigenvalue with |s| below it [per rev] is in `eigenvalues`; dense: infinity
  double complete_below = 0.0;
  double shift = 0.0;                    // Arnoldi: the real shift sigma [per rev]
  std::string fallback;                  // why Arnoldi gave way to the dense solve ("" when it did not)
  bool stable() const;  // no eigenvalue unstable()
};

// Throws ConvergenceError when the structural modes cannot be found (modal basis).
StabilityResult aeroelastic_stability(const beam::BladeModel& model, const Eigen::VectorXd& q,
                                      const StabilityOptions& options);

}  // namespace rota::hover
