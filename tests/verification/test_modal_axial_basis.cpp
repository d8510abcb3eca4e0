// The modal basis's axial mode ("axial mode used", docs/theory-forward-flight.md §3) on a blade whose first axial
// mode lies far above its bending and torsion modes: the shipped single-cell composite blade with
// a 20 deg swept tip (10 + 1 elements, as bench/bench_hover.cpp), whose first axial mode is its
// 42nd structural mode. A search among the lowest 30 modes used to miss it and leave the basis
// without it, silently.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "../example_blades.hpp"
#include "rota/core/error.hpp"
#include "rota/hover/aeroelastic_stability.hpp"
#include "rota/hover/hover_equilibrium.hpp"

namespace {

using namespace rota;

const hover::HoverResult& composite_hover() {
  static const hover::HoverResult h = [] {
    const beam::StructuralCase c = test::example_composite_blade("composite_blade_single_cell.yaml", 10, 20.0);
    hover::HoverOptions o;
    o.collective_deg = 8.0;
    return hover::solve_hover(c, o);
  }();
  return h;
}

hover::StabilityResult modal(int modes, int axial_modes) {
  const hover::HoverResult& h = composite_hover();
  hover::StabilityOptions so;
  so.method = hover::StabilityMethod::modal;
  so.modes = modes;
  so.axial_modes = axial_modes;
  return hover::aeroelastic_stability(*h.model, h.equilibrium.q, so);
}

std::complex<double> eigenvalue(const hover::StabilityResult& r, const std::string& label) {
  for (const auto& e : r.eigenvalues)
    if (e.label == label) return e.s;
  return {NAN, NAN};
}

}  // namespace

// The asked axial mode is in the basis (7 vectors, one mostly axial), and the modal 1L, with or
// without it, is within 2e-3 of the full system's (measured 1.6e-3 with, 1.3e-3 without: the
// axial mode carries the lag mode's Coriolis coupling with the axial motion, which the quasi-static
// substitution of the axial dofs otherwise represents; neither is closer in general).
TEST(ModalAxialBasis, TheFirstAxialModeIsFoundFarUpTheSpectrum) {
  const hover::HoverResult& h = composite_hover();
  const hover::StabilityResult full = hover::aeroelastic_stability(*h.model, h.equilibrium.q, {});
  const hover::StabilityResult m6 = modal(6, 0), m6a = modal(6, 1);
  EXPECT_EQ(m6.basis, 6);
  ASSERT_EQ(m6a.basis, 7);
  // the axial eigenvalue of the modal system: tens per rev, mostly axial kinetic energy
  double axial_share = 0.0, axial_frequency = 0.0;
  for (const auto& e : m6a.eigenvalues)
    if (e.participation.axial > axial_share) axial_share = e.participation.axial, axial_frequency = e.s.imag();
  EXPECT_GT(axial_share, 0.5);
  EXPECT_GT(axial_frequency, 20.0);
  const std::complex<double> ref = eigenvalue(full, "1L");
  const double without = std::abs(eigenvalue(m6, "1L") - ref) / std::abs(ref);
  const double with = std::abs(eigenvalue(m6a, "1L") - ref) / std::abs(ref);
  EXPECT_LT(with, 2e-3) << "with " << with << ", without " << without;
  EXPECT_LT(without, 2e-3) << "with " << with << ", without " << without;
  EXPECT_GT(std::abs(with - without), 1e-5);  // the axial mode does change the modal system
}

// More axial modes than the blade has: an input error, not a smaller basis.
TEST(ModalAxialBasis, AskingForMoreAxialModesThanTheBladeHasIsAnError) {
  EXPECT_THROW(modal(6, 1000), InputError);
}
