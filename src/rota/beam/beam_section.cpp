#include "rota/beam/beam_section.hpp"

namespace rota::beam {

BeamSection& BeamSection::operator+=(const BeamSection& o) {
  stiffness += o.stiffness;
  mass += o.mass;
  mass_offset += o.mass_offset;
  I_etaeta += o.I_etaeta;
  I_zetazeta += o.I_zetazeta;
  I_etazeta += o.I_etazeta;
  warping_stiffness += o.warping_stiffness;
  warping_shear += o.warping_shear;
  warping_mass += o.warping_mass;
  trapeze_radius2 += o.trapeze_radius2;
  return *this;
}

BeamSection BeamSection::operator*(double s) const {
  BeamSection r = *this;
  r.stiffness *= s;
  r.mass *= s;
  r.mass_offset *= s;
  r.I_etaeta *= s;
  r.I_zetazeta *= s;
  r.I_etazeta *= s;
  r.warping_stiffness *= s;
  r.warping_shear *= s;
  r.warping_mass *= s;
  r.trapeze_radius2 *= s;
  return r;
}

BeamSection interpolate(const BeamSection& a, const BeamSection& b, double t) {
  BeamSection r = a * (1.0 - t);
  r += b * t;
  return r;
}

BeamSection from_engineering(const EngineeringProperties& p) {
  BeamSection s;
  Matrix6& K = s.stiffness;
  K.setZero();
  // about the elastic axis with the tension centre at (eta_t, zeta_t): e11 = g11 + zeta k2 - eta k3
  const double et = p.tension_centre.x(), zt = p.tension_centre.y();
  K(0, 0) = p.EA;
  K(0, 4) = K(4, 0) = p.EA * zt;
  K(0, 5) = K(5, 0) = -p.EA * et;
  K(4, 4) = p.EI_flap + p.EA * zt * zt;
  K(5, 5) = p.EI_lag + p.EA * et * et;
  K(4, 5) = K(5, 4) = -p.EA * et * zt;
  const double rigid = 100.0 * p.EA;  // shear rigid: far above any physical shear stiffness
  K(1, 1) = p.GA_lag > 0 ? p.GA_lag : rigid;
  K(2, 2) = p.GA_flap > 0 ? p.GA_flap : rigid;
  K(3, 3) = p.GJ;
  s.mass = p.mass;
  s.mass_offset = p.mass_centre;
  const double me = p.mass_centre.x(), mz = p.mass_centre.y();
  s.I_etaeta = p.mass * (p.k_m1 * p.k_m1 + mz * mz);
  s.I_zetazeta = p.mass * (p.k_m2 * p.k_m2 + me * me);
  s.I_etazeta = p.mass * me * mz;
  s.warping_stiffness = p.warping_stiffness;
  s.warping_shear = p.warping_stiffness > 0 ? p.GJ : 0.0;
  // given (engineering decks: k_A / k_m), or the section's own when EA and EI are of one modulus
  s.trapeze_radius2 = p.k_A > 0 ? p.k_A * p.k_A : p.EA > 0 ? (p.EI_flap + p.EI_lag) / p.EA : 0.0;
  return s;
}

BeamSection from_matrices(const Matrix6& K, const Matrix6& M) {
  BeamSection s;
  s.stiffness = 0.5 * (K + K.transpose());
  s.mass = M(0, 0);
  // mass layout of the section solver: M(0,4) = int rho x3, M(0,5) = -int rho x2,
  // M(4,4) = int rho x3^2, M(5,5) = int rho x2^2, M(4,5) = -int rho x2 x3
  if (s.mass > 0) s.mass_offset = Eigen::Vector2d(-M(0, 5), M(0, 4)) / s.mass;
  s.I_etaeta = M(4, 4);
  s.I_zetazeta = M(5, 5);
  s.I_etazeta = -M(4, 5);
  if (K(0, 0) > 0) s.trapeze_radius2 = (K(4, 4) + K(5, 5)) / K(0, 0);
  return s;
}

}  // namespace rota::beam
