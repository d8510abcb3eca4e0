// The model choices the report leaves open, run both ways (docs/theory-beam.md): the root clamp
// of the shears (exact: section in its plane, or simple: v' = w' = gamma = 0), warping at the root
// (restrained or free) and warping at the sweep junction (continuous or independent).
#include <gtest/gtest.h>

#include <cmath>

#include "rota/structure/free_vibration.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

// A rotating blade with physical shear flexibility and restrained-warping constants.
StructuralCase base_case() {
  BeamSection s;
  s.stiffness = Matrix6::Zero();
  s.stiffness.diagonal() << 2e8, 2e7, 1e7, 2e4, 3e4, 6e5;  // N, N, N, N m^2 ...
  s.mass = 6.0;
  s.I_etaeta = 6.0 * 0.004 * 0.004;
  s.I_zetazeta = 6.0 * 0.05 * 0.05;
  s.warping_stiffness = 5.0;
  s.warping_shear = 4e4;
  s.warping_mass = 1e-6;
  StructuralCase c;
  c.rotor.radius = 5.0;
  c.rotor.root_offset = 0.25;
  c.rotor.rpm = 400;
  c.blade.elements = 12;
  c.blade.pretwist = {{0.25, 0.0}, {5.0, -8.0}};
  c.blade.stations = {{0.25, s, "s"}};
  c.blade.tip = {0.4, 25.0, 0.0, 2};
  return c;
}

std::vector<double> frequencies(const StructuralCase& c) {
  std::vector<double> f;
  for (const auto& m : structure::solve_modes(BladeModel(c), {6, true}).modes) f.push_back(m.frequency_hz);
  return f;
}

double worst_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(a[i] / b[i] - 1));
  return w;
}

}  // namespace

// A slender blade: the shear strain at the root is of order (bending stiffness / shear stiffness)
// / length^2 ~ 1e-5, so both clamps give the same frequencies within 1e-3; and they must differ
// (the choice is real: the simple clamp is stiffer).
TEST(BeamOptions, RootShearClampExactAndSimpleAgreeForASlenderBlade) {
  StructuralCase exact = base_case(), simple = base_case();
  simple.blade.options.exact_root_shear = false;
  const auto fe = frequencies(exact), fs = frequencies(simple);
  EXPECT_LT(worst_ratio(fe, fs), 1e-3);
  EXPECT_GT(worst_ratio(fe, fs), 0.0);
  for (size_t i = 0; i < fe.size(); ++i) EXPECT_GE(fs[i], fe[i] * (1 - 1e-12)) << i;
}

// Warping restrained at the root stiffens torsion only (on a blade without a swept tip, which
// would couple bending with torsion): the torsion frequencies rise, by about the Vlasov boundary
// layer sqrt(EGamma/GJ) / L ~ 3 % here, and the bending modes stay within 1e-4.
TEST(BeamOptions, RestrainedRootWarpingStiffensTorsionOnly) {
  StructuralCase restrained = base_case();
  restrained.blade.tip = {};
  StructuralCase free = restrained;
  free.blade.options.restrained_root_warping = false;
  const auto mr = structure::solve_modes(BladeModel(restrained), {6, true}).modes;
  const auto mf = structure::solve_modes(BladeModel(free), {6, true}).modes;
  for (size_t i = 0; i < mr.size(); ++i) {
    ASSERT_EQ(mr[i].label, mf[i].label);
    if (mr[i].label.back() == 'T') {
      EXPECT_GT(mr[i].frequency_hz, mf[i].frequency_hz * 1.001) << mr[i].label;
      EXPECT_LT(mr[i].frequency_hz, mf[i].frequency_hz * 1.10) << mr[i].label;
    } else {
      EXPECT_NEAR(mr[i].frequency_hz / mf[i].frequency_hz, 1.0, 1e-4) << mr[i].label;
    }
  }
}

// Continuous or independent warping at the sweep junction: a local difference at the kink; the
// first six frequencies agree within 0.5 %, and the independent warping is the more flexible.
TEST(BeamOptions, TipJunctionWarpingContinuousOrFree) {
  StructuralCase cont = base_case(), indep = base_case();
  indep.blade.options.continuous_tip_warping = false;
  const auto fc = frequencies(cont), fi = frequencies(indep);
  EXPECT_LT(worst_ratio(fc, fi), 5e-3);
  for (size_t i = 0; i < fc.size(); ++i) EXPECT_LE(fi[i], fc[i] * (1 + 1e-9)) << i;
}
