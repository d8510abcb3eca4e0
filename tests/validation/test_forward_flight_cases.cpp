// The shipped forward-flight baselines (examples/forward_flight/, the report's cases V5-V10 with
// the literature fill-ins of MODEL.md 12.1): the trends of trim against advance ratio that every
// propulsive trim of a helicopter rotor shows (the report's trim plots are lost, MODEL.md 11.3):
// the collective and the inflow dip at moderate speed (the induced inflow falls, then the
// propulsive tilt and the parasite drag take over), the longitudinal cyclic grows forward and the
// shaft tilts forward with speed; the 4/rev hub loads grow with speed; and the soft-in-plane
// blade's lag mode stays stable.
#include <gtest/gtest.h>

#include <filesystem>

#include "rota/analysis/floquet.hpp"
#include "rota/analysis/forward_flight.hpp"
#include "rota/io/blade_case.hpp"
#include "rota/io/case_file.hpp"

using namespace rota;

namespace {

struct Baseline {
  beam::StructuralCase structure;
  io::BladeSpec spec;
};

Baseline load(const std::string& name) {
  const io::Case c = io::load_case((std::filesystem::path(ROTA_EXAMPLES) / "forward_flight" / name).string());
  Baseline b;
  b.spec = io::required_blade(c);
  b.structure = io::aeroelastic_case(c, b.spec);
  return b;
}

}  // namespace

TEST(ForwardFlightCases, SoftInplaneTrimTrendsAgainstAdvanceRatio) {
  const Baseline b = load("soft_inplane_baseline.yaml");
  std::vector<analysis::ForwardFlightResult> r;
  for (double mu : {0.05, 0.15, 0.3}) {
    rotor::FlightCondition fc = *b.spec.flight.flight;
    fc.advance_ratio = mu;
    r.push_back(analysis::solve_forward_flight(b.structure, fc, b.spec.flight.solution));
  }
  EXPECT_LT(r[1].controls.collective, r[0].controls.collective);
  EXPECT_LT(r[1].controls.collective, r[2].controls.collective);
  EXPECT_LT(r[1].controls.inflow, r[0].controls.inflow);
  EXPECT_LT(r[1].controls.inflow, r[2].controls.inflow);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(r[i + 1].controls.cyclic_sin, r[i].controls.cyclic_sin);
    EXPECT_GT(r[i + 1].controls.shaft_angle, r[i].controls.shaft_angle);
    for (int k = 0; k < 6; ++k) EXPECT_GT(r[i + 1].hub.harmonic(4).amplitude()(k), r[i].hub.harmonic(4).amplitude()(k)) << k;
  }
  // trimmed to the weight: C_T = C_W cos(alpha) + C_D sin(alpha), about C_W
  for (const auto& x : r) EXPECT_NEAR(x.thrust_coefficient, 0.005, 1e-4);
  // the lightly damped soft-in-plane lag mode at mu = 0.3 is stable (Floquet, 24 samples)
  analysis::FloquetOptions fo;
  fo.coefficient_samples = 24;
  const analysis::FloquetResult fl = analysis::floquet_stability(*r[2].blade, r[2].controls, 0.3, r[2].response, fo);
  EXPECT_TRUE(fl.stable());
  bool lag = false;
  for (const auto& e : fl.exponents)
    if (e.label == "1L") {
      lag = true;
      EXPECT_LT(e.s.real(), -1e-3);
      EXPECT_NEAR(e.s.imag(), 0.73, 0.03);
    }
  EXPECT_TRUE(lag);
}
