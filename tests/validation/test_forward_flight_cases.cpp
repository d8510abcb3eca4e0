// The shipped forward-flight baselines (examples/forward_flight/, the report's cases V5-V10 with
// the literature fill-ins for the report's lost tables): the trends of trim against advance ratio that every
// propulsive trim of a helicopter rotor shows (the report's trim plots are lost):
// the collective and the inflow dip at moderate speed (the induced inflow falls, then the
// propulsive tilt and the parasite drag take over), the longitudinal cyclic grows forward and the
// shaft tilts forward with speed; the 4/rev hub loads grow with speed; and the soft-in-plane
// blade's lag mode stays stable.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "rota/flight/floquet.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"
#include "rota/output/flight_output.hpp"

using namespace rota;

namespace {

struct Baseline {
  beam::StructuralCase structure;
  input::BladeSpec spec;
};

Baseline load(const std::string& name) {
  const input::Case c = input::load_case((std::filesystem::path(ROTA_EXAMPLES) / "forward_flight" / name).string());
  Baseline b;
  b.spec = input::required_blade(c);
  b.structure = input::aeroelastic_case(c, b.spec);
  return b;
}

}  // namespace

TEST(ForwardFlightCases, SoftInplaneTrimTrendsAgainstAdvanceRatio) {
  const Baseline b = load("soft_inplane_baseline.yaml");
  std::vector<flight::ForwardFlightResult> r;
  for (double mu : {0.05, 0.15, 0.3}) {
    flight::FlightCondition fc = *b.spec.flight.flight;
    fc.advance_ratio = mu;
    r.push_back(flight::solve_forward_flight(b.structure, fc, b.spec.flight.solution));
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
  flight::FloquetOptions fo;
  fo.coefficient_samples = 24;
  const flight::FloquetResult fl = flight::floquet_stability(*r[2].blade, r[2].controls, 0.3, r[2].response, fo);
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

// Cases F1-F5 (examples/forward_flight/composite_two_cell_baseline.yaml, the report's Chapter X
// the report's stated trends): the two-cell composite blade at mu = 0.3, one design change at a time
// (input::with_parameter, as `rota sweep` makes them). "Sweep and ply angle change the 4/rev hub
// loads substantially, and ply orientation changes stability":
//  - 20 deg of tip sweep raises the vibration objective by more than 30 % (shipped results: 58 %)
//    and, through the flap-torsion coupling it brings, drives the 2F/1T pair unstable (the
//    sweep-induced coalescence instability of H3 and H6, now in forward flight);
//  - a horizontal-wall ply angle of 45 deg lowers the objective by more than 10 % (20 %);
//  - the vertical-wall ply angle moves the lag mode's damping: +15 deg makes 1L unstable, -15 deg
//    damps it more than the zero-ply blade;
//  - F5, the report's conclusion (the report's stated trends): ply orientation can remove the sweep-induced
//    instability: with 20 deg of sweep, a horizontal-wall ply angle of -40 deg makes 2F/1T stable.
namespace {

struct CompositePoint {
  flight::ForwardFlightResult flight;
  flight::FloquetResult floquet;
  double objective = 0.0;
  // the largest real part of the exponents with one of these labels (-inf if none)
  double least_damped(std::initializer_list<const char*> labels) const {
    double s = -std::numeric_limits<double>::infinity();
    for (const auto& e : floquet.exponents)
      for (const char* l : labels)
        if (e.label == l) s = std::max(s, e.s.real());
    return s;
  }
};

CompositePoint composite_point(const std::vector<std::pair<std::string, double>>& changes) {
  const std::string file = (std::filesystem::path(ROTA_EXAMPLES) / "forward_flight" / "composite_two_cell_baseline.yaml").string();
  std::ifstream in(file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  for (const auto& [path, value] : changes) text = input::with_parameter(text, file, path, value);
  const input::Case c = input::parse_case(text, file);
  const input::BladeSpec spec = input::required_blade(c);
  CompositePoint p;
  p.flight = flight::solve_forward_flight(input::aeroelastic_case(c, spec), *spec.flight.flight, spec.flight.solution);
  flight::FloquetOptions fo;  // as `rota floquet`: the case's solution block
  fo.steps_per_rev = spec.flight.floquet_steps;
  fo.coefficient_samples = spec.flight.floquet_samples;
  p.floquet = flight::floquet_stability(*p.flight.blade, p.flight.controls, 0.3, p.flight.response, fo);
  p.objective = flight::vibration_objective(p.flight);
  return p;
}

const char* const kLambdaH = "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle";
const char* const kLambdaV =
    "sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle";

}  // namespace

TEST(ForwardFlightCases, CompositeTwoCellSweepAndPlyAngleChangeHubLoadsAndStability) {
  const CompositePoint base = composite_point({});
  const CompositePoint swept = composite_point({{"blade.tip.sweep_deg", 20}});
  const CompositePoint h45 = composite_point({{kLambdaH, 45}});
  const CompositePoint vp15 = composite_point({{kLambdaV, 15}});
  const CompositePoint vm15 = composite_point({{kLambdaV, -15}});
  const CompositePoint swept_hm40 = composite_point({{"blade.tip.sweep_deg", 20}, {kLambdaH, -40}});
  std::printf("  objective: base %.4e, sweep 20 %.4e, Lambda_h 45 %.4e, Lambda_v +15 %.4e, -15 %.4e\n", base.objective,
              swept.objective, h45.objective, vp15.objective, vm15.objective);
  std::printf("  2F/1T least damped: base %+.4f, sweep 20 %+.4f; 1L: base %+.4f, Lambda_v +15 %+.4f, -15 %+.4f\n",
              base.least_damped({"2F", "1T"}), swept.least_damped({"2F", "1T"}), base.least_damped({"1L"}),
              vp15.least_damped({"1L"}), vm15.least_damped({"1L"}));
  std::printf("  sweep 20 with Lambda_h -40: 2F/1T least damped %+.4f\n", swept_hm40.least_damped({"2F", "1T"}));
  for (const CompositePoint* p : {&base, &swept, &h45, &vp15, &vm15, &swept_hm40}) EXPECT_NEAR(p->flight.thrust_coefficient, 0.005, 1e-4);
  EXPECT_GT(swept.objective, 1.3 * base.objective);
  EXPECT_LT(h45.objective, 0.9 * base.objective);
  EXPECT_LT(base.least_damped({"2F", "1T"}), -0.2);
  EXPECT_GT(swept.least_damped({"2F", "1T"}), 0.02);
  EXPECT_LT(base.least_damped({"1L"}), -0.02);
  EXPECT_GT(vp15.least_damped({"1L"}), 0.0);
  EXPECT_LT(vm15.least_damped({"1L"}), base.least_damped({"1L"}));
  EXPECT_LT(swept_hm40.least_damped({"2F", "1T"}), -0.05);
}

// With 20 deg of tip sweep and a horizontal-wall ply angle of +15 deg the trimmed blade diverges
// statically (a real exponent of about +9.9 per rev, examples/forward_flight/README.md). The
// monodromy matrix then resolves nothing else: the other multipliers, below 1e-13 of the
// largest, are reported at that floor as bounds (resolved = false), and the blade is unstable;
// the analysis does not abort.
TEST(ForwardFlightCases, CompositeStaticDivergenceIsReportedWithUnresolvedBounds) {
  const CompositePoint p = composite_point({{"blade.tip.sweep_deg", 20}, {kLambdaH, 15}});
  const auto& e = p.floquet.exponents;
  ASSERT_FALSE(e.empty());
  EXPECT_TRUE(e.front().resolved);
  EXPECT_GT(e.front().s.real(), 5.0);            // the divergence, least damped first
  EXPECT_NEAR(e.front().s.imag(), 0.0, 1e-12);  // a real exponent
  const double bound = e.front().s.real() + std::log(1e-13) / (2.0 * M_PI);
  int unresolved = 0;
  for (const auto& x : e) {
    if (x.resolved) continue;
    ++unresolved;
    EXPECT_NEAR(x.s.real(), bound, 1e-9);
  }
  EXPECT_GT(unresolved, 0);
  EXPECT_FALSE(p.floquet.stable());
}
