// Large deflection of the beam element under mesh refinement, against exact solutions: the
// elastica under a tip force (elliptic-integral closed form), the roll-up under a tip moment (a
// circular arc), the shear-flexible cantilever (Reissner's beam, integrated independently), and
// a three-dimensional tip load on isotropic and composite-coupled sections (convergence to the
// finest mesh). The element count goes 4, 8, ..., 128; the observed order of convergence is
// asserted while the error stands above the static solver's own accuracy (~1e-9 of the load).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../planar_beam_reference.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/structure/static_equilibrium.hpp"

using namespace rota;

namespace {

constexpr double kL = 10.0, kEI = 100.0;
const std::vector<int> kMeshes{4, 8, 16, 32, 64, 128};

beam::BeamSection isotropic(double EA, double GA = 0.0) {
  beam::EngineeringProperties p;
  p.EA = EA, p.GA_lag = GA, p.GA_flap = GA;
  p.EI_flap = kEI, p.EI_lag = 2 * kEI, p.GJ = 2 * kEI;
  p.mass = 1.0, p.k_m1 = p.k_m2 = 0.01;
  return beam::from_engineering(p);
}

struct TipResult {
  Eigen::Vector3d tip;  // tip displacement (blade frame) / L
  double twist = 0.0;
  int iterations = 0, load_steps = 0;
};

// Non-rotating cantilever of length kL clamped at the origin, dead tip loads (blade frame).
TipResult solve(int elements, const beam::BeamSection& s, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
  beam::StructuralCase c;
  c.rotor.radius = kL;
  c.rotor.root_offset = 0.0;
  c.rotor.rpm = 0.0;
  c.blade.elements = elements;
  c.blade.stations = {{0.0, s, "s"}};
  c.loads.tip_force = force;
  c.loads.tip_moment = moment;
  const structure::StaticResult r = structure::solve_static(beam::BladeModel(c));
  return {Eigen::Vector3d(r.tip.u1, r.tip.u2, r.tip.u3) / kL, r.tip.twist, r.iterations, r.load_steps};
}

// log2 of successive error ratios, for the errors above `floor`.
std::vector<double> observed_orders(const std::vector<double>& errors, double floor) {
  std::vector<double> p;
  for (size_t i = 0; i + 1 < errors.size(); ++i)
    if (errors[i + 1] > floor) p.push_back(std::log2(errors[i] / errors[i + 1]));
  return p;
}

// Errors of the tip position against `exact` over the meshes; prints the table of the docs.
std::vector<double> tip_errors(const char* name, const beam::BeamSection& s, const Eigen::Vector3d& force,
                               const Eigen::Vector3d& moment, const Eigen::Vector3d& exact) {
  std::vector<double> e;
  for (int n : kMeshes) {
    const TipResult r = solve(n, s, force, moment);
    e.push_back((r.tip - exact).norm());
    std::printf("%s  %3d el.  u1/L %.8f  u3/L %.8f  error %.2e  Newton %d / %d load steps\n", name, n, r.tip.x(),
                r.tip.z(), e.back(), r.iterations, r.load_steps);
    // a handful of Newton iterations per load step (at most 15)
    EXPECT_LE(r.iterations, 15 * r.load_steps) << name << " at " << n << " elements";
  }
  return e;
}

void expect_converges(const std::vector<double>& e, double min_order, double finest, const char* name) {
  for (double p : observed_orders(e, 1e-8)) EXPECT_GE(p, min_order) << name;
  EXPECT_LT(e.back(), finest) << name;
  for (size_t i = 1; i < e.size(); ++i) EXPECT_LT(e[i], e[i - 1] + 1e-8) << name << ": error grew at mesh " << i;
}

}  // namespace

// The elastica under a tip force P L^2 / EI = 0.5, 1, 2. EA L^2 / EI = 1e6 leaves an extension
// of ~P / EA = 1e-6 against the inextensible closed form, so the mesh convergence is measured
// against Reissner's beam with the same EA (and the model's shear-rigid GA = 100 EA), whose
// agreement with the closed form is checked to 1e-5; at 128 elements ROTA is within 1e-5 of
// the closed form too. The coarse meshes lock (order 3 or more is what refinement removes).
TEST(BeamLargeDeflection, ElasticaUnderATipForceConvergesToTheClosedForm) {
  const double EA = 1e6 * kEI / (kL * kL);
  for (double alpha : {0.5, 1.0, 2.0}) {
    const double P = alpha * kEI / (kL * kL);
    const test::ElasticaTip closed = test::elastica_tip_force(alpha);
    const test::PlanarTip ex = test::reissner_cantilever({kL, EA, 100 * EA, kEI}, 0.0, P, 0.0);
    const Eigen::Vector3d reissner(ex.x / kL - 1, 0.0, ex.z / kL), inextensible(-closed.shortening, 0.0, closed.deflection);
    EXPECT_LT((reissner - inextensible).norm(), 1e-5) << alpha;
    const std::vector<double> e = tip_errors("elastica", isotropic(EA), {0, 0, P}, {0, 0, 0}, reissner);
    expect_converges(e, 2.5, 1e-7, "elastica");
    EXPECT_LT(e.back() + (reissner - inextensible).norm(), 1e-5) << alpha;
  }
}

// Strongly extensible (EA L^2 / EI = 100: 1 % strain) and shear rigid (GA = 1e6 EA): against
// Reissner's beam integrated along the span, at order >= 2.5 down to 1e-7 of L.
TEST(BeamLargeDeflection, ExtensibleCantileverMatchesReissnersBeam) {
  const double EA = 100 * kEI / (kL * kL), GA = 1e6 * EA, P = 1.0 * kEI / (kL * kL);
  const test::PlanarTip ex = test::reissner_cantilever({kL, EA, GA, kEI}, 0.0, P, 0.0);
  const std::vector<double> e =
      tip_errors("extensible", isotropic(EA, GA), {0, 0, P}, {0, 0, 0}, {ex.x / kL - 1, 0, ex.z / kL});
  expect_converges(e, 2.5, 1e-7, "extensible");
}

// Shear flexible, with shear strains gamma = P / GA of 1 % and 0.3 % (GA = 100 P, 333 P): the
// element converges under refinement (order >= 2.5 to the 128-element tip), and its limit differs
// from Reissner's beam by a second-order amount in gamma, as the kinematics state (the section's
// rotation relative to the tangent enters to first order): the difference is below 2 gamma^2 and
// falls with gamma^2 (a ratio within 30 % of (0.01 / 0.003)^2).
TEST(BeamLargeDeflection, ShearFlexibleCantileverDiffersFromReissnersBeamAtSecondOrderInTheShear) {
  const double EA = 1e6 * kEI / (kL * kL), P = 1.0 * kEI / (kL * kL);
  std::vector<double> limit;
  for (double gamma : {0.01, 0.003}) {
    const double GA = P / gamma;
    const test::PlanarTip ex = test::reissner_cantilever({kL, EA, GA, kEI}, 0.0, P, 0.0);
    std::vector<TipResult> runs;
    for (int n : kMeshes) runs.push_back(solve(n, isotropic(EA, GA), {0, 0, P}, {0, 0, 0}));
    std::vector<double> e;
    for (size_t i = 0; i + 1 < runs.size(); ++i) {
      e.push_back((runs[i].tip - runs.back().tip).norm());
      std::printf("shear gamma %.3f  %3d el.  difference to 128 el. %.2e  Newton %d / %d\n", gamma, kMeshes[i], e.back(),
                  runs[i].iterations, runs[i].load_steps);
    }
    for (double p : observed_orders(e, 1e-6)) EXPECT_GE(p, 2.5) << gamma;  // above the solver's accuracy
    limit.push_back((runs.back().tip - Eigen::Vector3d(ex.x / kL - 1, 0, ex.z / kL)).norm());
    std::printf("shear gamma %.3f: tip/L (%.8f, %.8f), Reissner (%.8f, %.8f), difference %.2e\n", gamma,
                runs.back().tip.x(), runs.back().tip.z(), ex.x / kL - 1, ex.z / kL, limit.back());
    EXPECT_LT(limit.back(), 2 * gamma * gamma) << gamma;
  }
  const double ratio = limit[0] / limit[1], expected = std::pow(0.01 / 0.003, 2);
  EXPECT_NEAR(ratio / expected, 1.0, 0.3);
}

// Pure tip moment M: no axial or shear force, so the beam rolls up into an arc of curvature
// M / EI, shear-rigid or shear-flexible (EA = GA = 1e4, EI = 100, L = 10 as in BeamDyn's
// roll-up). Up to 80 deg: the Euler-angle triad of the kinematics is singular at 90 deg
// (docs/theory-beam.md, "Range of the kinematics").
TEST(BeamLargeDeflection, RollUpUnderATipMomentIsACircularArc) {
  for (double GA : {1e6, 1e4})
    for (double deg : {36.0, 72.0, 80.0}) {
      if (GA == 1e4 && deg != 72.0) continue;  // shear flexible: BeamDyn's 72 deg case
      const double theta = deg * M_PI / 180, k = theta / kL;
      const Eigen::Vector3d exact(std::sin(theta) / (k * kL) - 1, 0, (1 - std::cos(theta)) / (k * kL));
      // a moment about -j_b turns the tip up (k_b)
      const std::vector<double> e = tip_errors("roll-up", isotropic(1e4, GA), {0, 0, 0}, {0, -k * kEI, 0}, exact);
      expect_converges(e, 2.5, 1e-7, "roll-up");
    }
}

// Tip force in lag and flap with a tip torque, on an isotropic section with EI_lag = 2 EI_flap
// and on a composite section with extension-twist, bending-twist and shear couplings: the tip
// converges to the finest mesh's at order >= 2.5 (no closed form; the differences are printed).
TEST(BeamLargeDeflection, ThreeDimensionalTipLoadConvergesOnIsotropicAndCoupledSections) {
  beam::Matrix6 K = isotropic(1e4, 1e4).stiffness;
  beam::Matrix6 C = K;
  C(0, 3) = C(3, 0) = 0.3 * std::sqrt(K(0, 0) * K(3, 3));  // extension-twist
  C(3, 4) = C(4, 3) = 0.3 * std::sqrt(K(3, 3) * K(4, 4));  // flap bending-twist
  C(1, 5) = C(5, 1) = 0.2 * std::sqrt(K(1, 1) * K(5, 5));  // shear-bending
  beam::Matrix6 M = beam::Matrix6::Identity();
  M.bottomRightCorner<3, 3>() *= 1e-4;
  const std::vector<std::pair<const char*, beam::BeamSection>> sections{
      {"isotropic", isotropic(1e4, 1e4)}, {"coupled", beam::from_matrices(C, M)}};
  const Eigen::Vector3d force(0.0, 0.6, 0.8), moment(0.5, 0.0, 0.0);
  for (const auto& [name, s] : sections) {
    std::vector<TipResult> runs;
    for (int n : kMeshes) runs.push_back(solve(n, s, force, moment));
    const TipResult& fine = runs.back();
    EXPECT_GT(fine.tip.z(), 0.2) << name;  // a large deflection: more than 20 % of L
    std::vector<double> e;
    for (size_t i = 0; i + 1 < runs.size(); ++i) {
      e.push_back((runs[i].tip - fine.tip).norm() + std::abs(runs[i].twist - fine.twist));
      std::printf("3-D %s  %3d el.  tip/L (%.8f, %.8f, %.8f)  twist %.8f  difference to 128 el. %.2e  Newton %d / %d\n",
                  name, kMeshes[i], runs[i].tip.x(), runs[i].tip.y(), runs[i].tip.z(), runs[i].twist, e.back(),
                  runs[i].iterations, runs[i].load_steps);
      EXPECT_LE(runs[i].iterations, 15 * runs[i].load_steps) << name;
    }
    for (double p : observed_orders(e, 1e-6)) EXPECT_GE(p, 2.5) << name;
    EXPECT_LT(e[e.size() - 1], 1e-6) << name;  // 64 against 128 elements
  }
}
