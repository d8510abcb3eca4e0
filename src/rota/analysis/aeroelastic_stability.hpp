#pragma once
// Linearized aeroelastic stability about an equilibrium (MODEL.md 9.4, step 2; 9.1; 9.3): the
// blade equations with their airloads linearized there, M x'' + C x' + K x = 0 (K, C, M exact from
// automatic differentiation, aerodynamic derivatives included), solved as an eigenproblem on the
// full finite-element system or on a basis of rotating modes, with the axial dofs kept or
// substituted by their quasi-static solution.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "rota/analysis/free_vibration.hpp"
#include "rota/beam/blade_model.hpp"

namespace rota::analysis {

enum class StabilityMethod { full, modal };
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
};

struct Eigenvalue {
  std::complex<double> s;     // per rev (divided by Omega)
  double frequency_hz = 0.0;  // |Im s| Omega / 2 pi
  double damping_ratio = 0.0; // -Re s / |s|
  std::string label;          // "1L", "1F", "1T", ... by kinetic-energy participation
  Participation participation;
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
  bool stable() const;  // no eigenvalue unstable()
};

// Throws ConvergenceError when the structural modes cannot be found (modal basis).
StabilityResult aeroelastic_stability(const beam::BladeModel& model, const Eigen::VectorXd& q,
                                      const StabilityOptions& options);

}  // namespace rota::analysis
