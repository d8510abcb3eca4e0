#include "rota/structure/uniform_blade.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/core/error.hpp"
#include "rota/numerics/convergence.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::structure {
namespace {

struct Fundamentals {
  double flap = 0, lag = 0, torsion = 0;  // per rev
};

beam::StructuralCase with_stiffness(const beam::StructuralCase& c, const UniformTarget& t, const Eigen::Vector3d& s) {
  beam::EngineeringProperties p;
  p.EI_flap = s(0);
  p.EI_lag = s(1);
  p.GJ = s(2);
  const double R = c.rotor.radius;
  p.EA = t.axial_to_flap > 0 ? t.axial_to_flap * s(0) : 1e4 * std::max(s(0), s(1)) / (R * R) * 100.0;
  p.mass = t.mass_per_length;
  // the polar radius of gyration split equally between the two axes (a thin blade: chordwise)
  p.k_m1 = 0.0;
  p.k_m2 = t.radius_of_gyration;
  p.k_A = t.k_A;  // GJ is then tuned with the T k_A^2 it adds
  beam::StructuralCase u = c;
  const beam::BeamSection sec = beam::from_engineering(p);
  u.blade.stations = {{c.rotor.root_offset, sec, "uniform"}, {c.rotor.radius, sec, "uniform"}};
  return u;
}

Fundamentals fundamentals(const beam::StructuralCase& c) {
  const beam::BladeModel model(c);
  ModesOptions o;
  o.count = 12;
  const ModesResult r = solve_modes(model, o);
  Fundamentals f;
  for (const Mode& m : r.modes) {
    if (m.label == "1F") f.flap = m.frequency_per_rev;
    if (m.label == "1L") f.lag = m.frequency_per_rev;
    if (m.label == "1T") f.torsion = m.frequency_per_rev;
  }
  return f;
}

}  // namespace

beam::StructuralCase tune_uniform_blade(const beam::StructuralCase& c, const UniformTarget& t) {
  const double Om = c.rotor.omega();
  const double L = c.rotor.radius - c.rotor.root_offset;
  const double m = t.mass_per_length;
  if (Om <= 0 || m <= 0 || t.flap_per_rev <= 0 || t.lag_per_rev <= 0 || t.torsion_per_rev <= 0)
    throw std::invalid_argument("uniform blade: rpm, mass and the three frequencies must be positive");
  const double Ip = m * t.radius_of_gyration * t.radius_of_gyration;
  // first guesses: the non-rotating cantilever and torsion formulas with the rotating increment removed
  const double b4 = std::pow(1.8751, 4);
  Eigen::Vector3d s(std::max(t.flap_per_rev * t.flap_per_rev - 1.0, 0.02) * Om * Om * m * std::pow(L, 4) / b4,
                    std::max(t.lag_per_rev * t.lag_per_rev, 0.02) * Om * Om * m * std::pow(L, 4) / b4,
                    std::max(t.torsion_per_rev * t.torsion_per_rev - 1.0, 0.1) * Om * Om * Ip * 4 * L * L / (M_PI * M_PI));
  const Eigen::Vector3d target(t.flap_per_rev, t.lag_per_rev, t.torsion_per_rev);
  auto freq = [&](const Eigen::Vector3d& x) {
    const Fundamentals f = fundamentals(with_stiffness(c, t, x));
    return Eigen::Vector3d(f.flap, f.lag, f.torsion);
  };
  // Newton on log(stiffness) with a diagonal finite-difference Jacobian of the squared frequencies.
  // The relative error's floor: the eigenvalues' round-off is relative to the largest of the three
  // (omega^2 spread over (f_max / f_min)^2), halved in the frequency.
  const double spread = std::pow(target.maxCoeff() / target.minCoeff(), 2);
  numerics::ConvergenceTest test;
  constexpr int kMaxIterations = 30;
  for (int it = 0; it < kMaxIterations; ++it) {
    const Eigen::Vector3d f = freq(s);
    if (f.minCoeff() <= 0) throw ConvergenceError("uniform blade: a fundamental mode (1F, 1L or 1T) was not found");
    const Eigen::Vector3d err = (f - target).cwiseQuotient(target);
    if (test.check(numerics::ResidualPart{err.cwiseAbs().maxCoeff(), numerics::roundoff_floor(spread), 1e-7}, it, it + 1 == kMaxIterations))
      return with_stiffness(c, t, s);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d sp = s;
      sp(k) *= 1.01;
      const double fk = freq(sp)(k);
      const double slope = (fk * fk - f(k) * f(k)) / std::log(1.01);
      if (slope <= 0) throw ConvergenceError("uniform blade: frequency does not increase with stiffness");
      const double step = std::clamp((target(k) * target(k) - f(k) * f(k)) / slope, -2.0, 2.0);
      s(k) *= std::exp(step);
    }
  }
  throw ConvergenceError(fmt::format("uniform blade: the stiffnesses for {:.4g}/{:.4g}/{:.4g} per rev were not found "
                                     "(relative frequency error {}); check that the targets are ordered as a "
                                     "uniform blade can have them",
                                     t.flap_per_rev, t.lag_per_rev, t.torsion_per_rev, test.summary()));
}

}  // namespace rota::structure
