#pragma once
// Independent references for the large-deflection tests of the beam element:
// - the inextensible elastica of a cantilever under a dead tip force normal to its axis, in
//   closed form with elliptic integrals (Bisshopp & Drucker 1945);
// - the planar cantilever of Reissner's extensible, shear-deformable beam under a dead tip
//   force and moment, integrated along the span (fourth-order Runge-Kutta) with a secant
//   iteration on the root moment so that the tip moment is met (shooting).
#include <array>
#include <cmath>
#include <stdexcept>

namespace rota::test {

struct ElasticaTip {
  double angle;       // tip rotation, rad
  double deflection;  // tip displacement normal to the undeformed axis / L
  double shortening;  // tip displacement along the axis toward the root / L
};

// alpha = P L^2 / EI. With p = sqrt((1 + sin theta_L) / 2) and sin phi1 = 1 / (p sqrt 2), the
// tip angle solves sqrt(alpha) = K(p) - F(p, phi1); then
// deflection = 1 - 2 (E(p) - E(p, phi1)) / sqrt(alpha), shortening = 1 - sqrt(2 sin theta_L / alpha).
inline ElasticaTip elastica_tip_force(double alpha) {
  auto parts = [](double t, double& p, double& phi1) {
    p = std::sqrt((1 + std::sin(t)) / 2);
    phi1 = std::asin(1 / (p * std::sqrt(2.0)));
  };
  auto f = [&](double t) {
    double p, phi1;
    parts(t, p, phi1);
    return std::comp_ellint_1(p) - std::ellint_1(p, phi1) - std::sqrt(alpha);
  };
  double a = 1e-12, b = M_PI / 2 - 1e-12;  // f rises from -sqrt(alpha) to +inf
  if (f(a) * f(b) > 0) throw std::runtime_error("elastica: no tip angle below 90 deg");
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (f(a) * f(m) <= 0 ? b : a) = m;
  }
  const double t = 0.5 * (a + b);
  double p, phi1;
  parts(t, p, phi1);
  return {t, 1 - 2 * (std::comp_ellint_2(p) - std::ellint_2(p, phi1)) / std::sqrt(alpha),
          1 - std::sqrt(2 * std::sin(t) / alpha)};
}

struct PlanarBeam {
  double length, EA, GA, EI;
};
struct PlanarTip {
  double x, z, angle;  // tip position from the root (x along the undeformed axis), section rotation
};

// Dead tip force (Fx, Fz) and tip moment M (positive turning x toward z).
inline PlanarTip reissner_cantilever(const PlanarBeam& b, double Fx, double Fz, double M, int steps = 4000) {
  using S = std::array<double, 4>;  // x, z, theta, internal moment m (theta' = m / EI)
  auto rate = [&](const S& y) {
    const double c = std::cos(y[2]), s = std::sin(y[2]);
    const double N = Fx * c + Fz * s, V = -Fx * s + Fz * c;
    const double e = N / b.EA, g = V / b.GA;
    const double xp = (1 + e) * c - g * s, zp = (1 + e) * s + g * c;
    return S{xp, zp, y[3] / b.EI, -xp * Fz + zp * Fx};
  };
  auto shoot = [&](double m0, S& end) {
    S y{0, 0, 0, m0};
    const double h = b.length / steps;
    for (int i = 0; i < steps; ++i) {
      const S k1 = rate(y);
      S t;
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k1[j];
      const S k2 = rate(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k2[j];
      const S k3 = rate(t);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + h * k3[j];
      const S k4 = rate(t);
      for (int j = 0; j < 4; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    end = y;
    return y[3] - M;
  };
  const double scale = std::abs(M) + (std::abs(Fx) + std::abs(Fz)) * b.length;
  double m0 = M + Fz * b.length, m1 = 1.01 * m0 + 1e-3 * scale;  // the small-deflection root moment first
  S end;
  double f0 = shoot(m0, end), f1 = shoot(m1, end);
  for (int it = 0; it < 100 && std::abs(f1) > 1e-13 * scale; ++it) {
    const double m2 = m1 - f1 * (m1 - m0) / (f1 - f0);
    m0 = m1, f0 = f1, m1 = m2;
    f1 = shoot(m1, end);
  }
  if (std::abs(f1) > 1e-10 * scale) throw std::runtime_error("reissner_cantilever: shooting did not converge");
  return {end[0], end[1], end[2]};
}

}  // namespace rota::test
