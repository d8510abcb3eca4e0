#include "rota/flight/trim_equations.hpp"

#include <algorithm>
#include <cmath>

namespace rota::flight {

TrimVector to_vector(const Controls& u) {
  TrimVector v;
  v << u.collective, u.cyclic_cos, u.cyclic_sin, u.shaft_angle, u.inflow;
  return v;
}

Controls from_vector(const TrimVector& v) { return {v(0), v(1), v(2), v(3), v(4)}; }

std::vector<int> trim_unknowns(TrimKind kind) {
  switch (kind) {
    case TrimKind::propulsive: return {kCollective, kCyclicCos, kCyclicSin, kShaftAngle, kInflow};
    case TrimKind::wind_tunnel: return {kCollective, kCyclicCos, kCyclicSin, kInflow};
    case TrimKind::controls: return {kInflow};
  }
  return {};
}

std::string trim_variable_name(int v) {
  static const char* names[] = {"collective", "cyclic_cos", "cyclic_sin", "shaft_angle", "inflow"};
  return names[v];
}

double drag_coefficient(const FlightCondition& fc, double alpha) {
  const double v = fc.advance_ratio / std::cos(alpha);
  return 0.5 * v * v * fc.helicopter.flat_plate_area_ratio;
}

namespace {

// Shaft axes: x aft, z up along the shaft, tilted forward by alpha and rolled by phi toward the
// advancing side. The rotor's mean force F and moment M on the airframe, the weight W (vertical)
// and the drag D (horizontal, aft) balance:
//   f1 = F_z - W cos a cos phi - D sin a,  f2 = F_x - W sin a + D cos a,
//   lateral: F_y + W cos a sin phi = 0, which gives the roll angle phi; with it eliminated,
//   W cos a cos phi = sqrt((W cos a)^2 - F_y^2) in f1,
//   f3 = M_y - z_cg F_x + x_cg F_z + (z_d - z_cg) D cos a + (x_d - x_cg) D sin a  (pitch about the c.g.),
//   f4 = M_x + z_cg F_y                                                         (roll about the c.g.),
//   f5 = lambda - mu tan a - C_T / (2 sqrt(mu^2 + lambda^2))                    (momentum inflow).
double inflow_equation(double mu, double alpha, double lambda, double ct) {
  return lambda - mu * std::tan(alpha) - ct / (2.0 * std::sqrt(mu * mu + lambda * lambda));
}

// The weight's component along the shaft when the rolled helicopter balances the lateral force F_y
// (W_a = W cos a): W_a cos phi with W_a sin phi = -F_y. A lateral force beyond the weight (never in
// trim) leaves no vertical component.
double vertical_weight(double Wa, double Fy) { return std::sqrt(std::max(0.0, Wa * Wa - Fy * Fy)); }

}  // namespace

double lateral_tilt(const FlightCondition& fc, double shaft_angle, const Load6& hub_coefficients) {
  if (fc.trim != TrimKind::propulsive) return 0.0;
  const double Wa = fc.helicopter.weight_coefficient * std::cos(shaft_angle);
  return std::asin(std::clamp(-hub_coefficients(1) / Wa, -1.0, 1.0));
}

Eigen::VectorXd trim_residual(const FlightCondition& fc, const Controls& u, const TrimInputs& in) {
  const Load6& C = in.hub_coefficients;
  const double a = u.shaft_angle, mu = fc.advance_ratio;
  const Helicopter& h = fc.helicopter;
  const double W = h.weight_coefficient, D = drag_coefficient(fc, a);
  const double f5 = inflow_equation(mu, a, u.inflow, C(2));
  switch (fc.trim) {
    case TrimKind::propulsive: {
      Eigen::VectorXd r(5);
      r << C(2) - vertical_weight(W * std::cos(a), C(1)) - D * std::sin(a), C(0) - W * std::sin(a) + D * std::cos(a),
          C(4) - h.z_cg * C(0) + h.x_cg * C(2) + (h.z_drag - h.z_cg) * D * std::cos(a) +
              (h.x_drag - h.x_cg) * D * std::sin(a),
          C(3) + h.z_cg * C(1), f5;
      return r;
    }
    case TrimKind::wind_tunnel: {
      Eigen::VectorXd r(4);
      r << C(2) - fc.ct_over_sigma * in.solidity, in.flap_1c, in.flap_1s, f5;
      return r;
    }
    case TrimKind::controls: return Eigen::VectorXd::Constant(1, f5);
  }
  return {};
}

Eigen::MatrixXd trim_residual_load_gradient(const FlightCondition& fc, const Controls& u,
                                            const TrimInputs& in) {
  const double mu = fc.advance_ratio, lam = u.inflow;
  const double dct = -1.0 / (2.0 * std::sqrt(mu * mu + lam * lam));  // d f5 / d C_T
  const Helicopter& h = fc.helicopter;
  switch (fc.trim) {
    case TrimKind::propulsive: {
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(5, 8);
      G(0, 2) = 1.0;
      {  // d f1 / d F_y: through the roll angle
        const double Wa = h.weight_coefficient * std::cos(u.shaft_angle), v = vertical_weight(Wa, in.hub_coefficients(1));
        G(0, 1) = v > 0.0 ? in.hub_coefficients(1) / v : 0.0;
      }
      G(1, 0) = 1.0;
      G(2, 4) = 1.0, G(2, 0) = -h.z_cg, G(2, 2) = h.x_cg;
      G(3, 3) = 1.0, G(3, 1) = h.z_cg;
      G(4, 2) = dct;
      return G;
    }
    case TrimKind::wind_tunnel: {
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(4, 8);
      G(0, 2) = 1.0;
      G(1, 6) = 1.0;
      G(2, 7) = 1.0;
      G(3, 2) = dct;
      return G;
    }
    case TrimKind::controls: {
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(1, 8);
      G(0, 2) = dct;
      return G;
    }
  }
  (void)in;
  return {};
}

}  // namespace rota::flight
