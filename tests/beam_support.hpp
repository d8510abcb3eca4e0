#pragma once
// Shared helpers of the blade-level validation tests: a uniform hingeless blade built in C++,
// node look-up, the mass-weighted modal assurance criterion, and the closed-form linear
// Timoshenko cantilever the static tests are checked against.
#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rota/beam/blade_input.hpp"
#include "rota/beam/blade_model.hpp"

namespace rota::test {

// Uniform hingeless blade: one station, `elements` straight elements from root_offset to radius.
inline beam::StructuralCase uniform_blade(const beam::BeamSection& s, double root_offset, double radius,
                                          int elements, double rpm) {
  beam::StructuralCase c;
  c.rotor.radius = radius;
  c.rotor.root_offset = root_offset;
  c.rotor.rpm = rpm;
  c.blade.elements = elements;
  c.blade.stations = {{root_offset, s, "uniform"}};
  return c;
}

// The small pretwisted, preconed blade with a swept and drooped tip (4 + 1 elements, R = 2 m,
// 400 rpm, 9 deg collective) on which the residual and its derivatives are checked: every
// geometric term is nonzero. No aerodynamics: each test sets its own.
inline beam::StructuralCase swept_test_blade(double precone_deg) {
  beam::StructuralCase c;
  c.rotor.radius = 2.0;
  c.rotor.root_offset = 0.15;
  c.rotor.rpm = 400;
  c.rotor.precone_deg = precone_deg;
  c.rotor.collective_deg = 9.0;
  c.blade.elements = 4;
  c.blade.pretwist = {{0.15, 0.0}, {2.0, -10.0}};
  beam::EngineeringProperties ep;
  ep.EA = 2e7, ep.GJ = 4e3, ep.EI_flap = 3e3, ep.EI_lag = 9e4, ep.mass = 2.0, ep.k_m1 = 0.01, ep.k_m2 = 0.03;
  c.blade.stations = {{0.15, beam::from_engineering(ep), "s"}};
  c.blade.tip = {0.25, 20.0, -8.0, 1};
  return c;
}

// n numbers uniform in [-scale, scale], reproducible from the seed (states and directions of
// the derivative checks).
inline Eigen::VectorXd random_state(int n, double scale, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = u(gen);
  return v;
}

// The node at arc length s from the root (throws when no node is there).
inline const beam::NodeDeflection& node_at(const std::vector<beam::NodeDeflection>& nodes, double s) {
  for (const auto& d : nodes)
    if (std::abs(d.s - s) < 1e-9 * (1.0 + std::abs(s))) return d;
  throw std::runtime_error("no node at s = " + std::to_string(s));
}

// Mass-weighted modal assurance criterion of two real shapes: 1 for the same shape.
inline double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& M) {
  const double ab = a.dot(M * b);
  return ab * ab / (a.dot(M * a) * b.dot(M * b));
}

// Linear Timoshenko cantilever under tip loads, from the 6x6 section stiffness K (the section
// solver's order [gamma11, gamma12, gamma13, kappa1, kappa2, kappa3], about the beam's reference
// line, uniform along the span, no pretwist).
//
// Derivation. The beam lies along x1 from the clamp (x = 0) to the free end (x = L) and carries
// a tip force F = (F1, F2, F3) and a tip moment Q = (Q1, Q2, Q3) in the section axes (x2 = eta
// chordwise, x3 = zeta flapwise up). Equilibrium of the part [x, L] gives the stress resultants
// at x (the solver's [N1, T2, T3, M1, M2, M3]): the force is F everywhere and the moment is the
// tip load moved to the section point, Q + (L - x) e1 x F = Q + (L - x)(-F3 e2 + F2 e3). So
//     R(x) = R0 + (L - x) R1,  R0 = (F1, F2, F3, Q1, Q2, Q3),  R1 = (0, 0, 0, 0, -F3, F2).
// The generalized strains are eps(x) = C R(x) with the compliance C = K^-1.
// Kinematics. With e11 = gamma11 + zeta kappa2 - eta kappa3, kappa2 = theta2' and kappa3 = theta3'
// where theta2, theta3 are the section rotations about x2 and x3 (theta2 > 0 turns the section
// normal from e1 toward -e3, theta3 > 0 toward +e2); the twist phi has phi' = kappa1. The shear
// strains are the angles between the axis tangent and the section normal, gamma13 = w' + theta2
// and gamma12 = v' - theta3, so
//     w' = gamma13 - theta2,   v' = gamma12 + theta3
// (pure bending: w'' = -kappa2, e11 = -zeta w'', the upper fibre shortens when the beam curves
// up). The clamp keeps the root section in its plane, phi = theta2 = theta3 = 0 at x = 0 (the
// model's exact_root_shear clamp; its root slope is then the shear strain there).
// Integrating from the root, with I(x) = int_0^x R = x R0 + (L x - x^2 / 2) R1:
//     phi(x) = [C I(x)]_torsion,  theta2(x) = [C I(x)]_kappa2,  theta3(x) = [C I(x)]_kappa3,
//     w'(x) = [C R(x)]_gamma13 - [C I(x)]_kappa2,  v'(x) = [C R(x)]_gamma12 + [C I(x)]_kappa3.
// Free (Saint-Venant) warping everywhere: the beam model restrains the warping at the root,
// which stiffens the torsion near the clamp by about 1 % for the Chandra boxes.
struct LinearCantilever {
  Eigen::Matrix<double, 6, 6> C;
  Eigen::Matrix<double, 6, 1> R0, R1;
  double L;

  LinearCantilever(const Eigen::Matrix<double, 6, 6>& K, double length, const Eigen::Vector3d& force,
                   const Eigen::Vector3d& moment)
      : C(K.inverse()), L(length) {
    R0 << force(0), force(1), force(2), moment(0), moment(1), moment(2);
    R1 << 0.0, 0.0, 0.0, 0.0, -force(2), force(1);
  }
  Eigen::Matrix<double, 6, 1> strains(double x) const { return C * (R0 + (L - x) * R1); }
  Eigen::Matrix<double, 6, 1> integral(double x) const { return C * (x * R0 + (L * x - 0.5 * x * x) * R1); }
  double twist(double x) const { return integral(x)(3); }
  double slope_flap(double x) const { return strains(x)(2) - integral(x)(4); }
  double slope_lag(double x) const { return strains(x)(1) + integral(x)(5); }
};

}  // namespace rota::test
