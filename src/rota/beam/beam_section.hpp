#pragma once
// The properties of one blade cross-section as the beam element needs them, about the elastic
// axis (the shear centre) in the section axes eta (chordwise, toward the leading edge = x2) and
// zeta (flapwise, up = x3). Built from a section analysis or from engineering properties.
#include <Eigen/Dense>

namespace rota::beam {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct BeamSection {
  // 6x6 Timoshenko stiffness about the elastic axis, in the section solver's order
  // [extension, shear_eta, shear_zeta, torsion, bending about eta (kappa2), bending about zeta (kappa3)]
  // with the axial strain e11 = gamma11 + zeta kappa2 - eta kappa3.
  Matrix6 stiffness = Matrix6::Zero();
  double mass = 0.0;                    // per unit length
  Eigen::Vector2d mass_offset{0, 0};    // mass centre (eta, zeta) from the elastic axis
  double I_etaeta = 0.0;                // int rho zeta^2 dA (flapwise), about the elastic axis
  double I_zetazeta = 0.0;              // int rho eta^2 dA (chordwise), about the elastic axis
  double I_etazeta = 0.0;               // int rho eta zeta dA
  // Restrained warping (Benscoter-type correction on top of the free-warping 6x6; 0 = none):
  double warping_stiffness = 0.0;       // E Gamma = int Q11 Psi^2 (Psi orthogonal to 1, eta, zeta)
  double warping_shear = 0.0;           // G_w = GJ_polar - GJ: penalty on (alpha - twist rate)
  double warping_mass = 0.0;            // int rho Psi^2
  double trapeze_radius2 = 0.0;         // k_A^2 = EAC0 / EA: trapeze (tension-torsion) effect

  BeamSection& operator+=(const BeamSection& o);
  BeamSection operator*(double s) const;
};

// Linear interpolation a + t (b - a), entry by entry.
BeamSection interpolate(const BeamSection& a, const BeamSection& b, double t);

// Engineering properties of a section (the case file's `properties:`), about the elastic axis.
struct EngineeringProperties {
  double EA = 0, GJ = 0, EI_flap = 0, EI_lag = 0;  // EI_flap: bending about eta (flapwise)
  double GA_lag = 0, GA_flap = 0;   // shear stiffness along eta / zeta; 0: shear rigid (100 EA)
  double mass = 0;                  // per unit length
  double k_m1 = 0, k_m2 = 0;        // mass radii of gyration: I_etaeta = m k_m1^2, I_zetazeta = m k_m2^2
  Eigen::Vector2d mass_centre{0, 0};     // (eta, zeta) of the mass centre from the elastic axis
  Eigen::Vector2d tension_centre{0, 0};  // (eta, zeta) of the tension centre from the elastic axis
  double warping_stiffness = 0;     // E Gamma (0: no restrained-warping stiffness)
  // Tension-torsion radius: the modulus-weighted polar radius of gyration about the tension
  // centre, int E r^2 dA = EA k_A^2 (the T k_A^2 torsion stiffening). 0: (EI_flap + EI_lag) / EA.
  double k_A = 0;
};
BeamSection from_engineering(const EngineeringProperties& p);

// From a full 6x6 stiffness and 6x6 mass matrix about the elastic axis (the section solver's
// order and mass layout, conjugate to [u1, u2, u3, theta1, theta2, theta3]).
BeamSection from_matrices(const Matrix6& stiffness, const Matrix6& mass_matrix);

}  // namespace rota::beam
