// Sensitivities of the forward-flight solution (docs/theory-sensitivities.md): the direct
// (implicit-function) derivatives against central differences of re-solves on the same fixed
// modal basis (the same quantity: agreement to the differences' accuracy), against re-solves
// with the basis rebuilt (the optimizer's functions: the fixed-basis approximation's error), and
// against closed forms: the wind-tunnel trim's C_T = sigma C_T/sigma, and the collective's
// response to the weight coefficient of a rigid-like blade against the rigid-blade trim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rota/flight/flight_sensitivity.hpp"
#include "rota/flight/rigid_trim.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test text lacks: " + from);
  return s.replace(pos, from.size(), to);
}

// A case file's text in memory: its design and solution options, and its numbers as parameters
// (as `rota trim --sensitivity PATH` makes them).
struct FlightCase {
  std::string text, file;

  flight::DesignPoint design(const std::string& t) const {
    const input::Case c = input::parse_case(t, file);
    const input::BladeSpec spec = input::required_blade(c);
    return {input::aeroelastic_case(c, spec), *spec.flight.flight};
  }
  flight::DesignPoint design() const { return design(text); }
  flight::ForwardFlightOptions options() const {
    return input::required_blade(input::parse_case(text, file)).flight.solution;
  }
  flight::DesignParameter parameter(const std::string& path, double zero_scale = 1.0) const {
    flight::DesignParameter p;
    p.name = path;
    p.value = input::parameter_value(text, file, path);
    p.zero_scale = zero_scale;
    p.at = [this, path](double v) { return design(input::with_parameter(text, file, path, v)); };
    return p;
  }
  flight::ForwardFlightResult solve() const {
    const flight::DesignPoint d = design();
    return flight::solve_forward_flight(d.structure, d.flight, options());
  }
};

// examples/forward_flight/soft_inplane_baseline.yaml (uniform, EI_flap given), on 6 modes and
// 5 harmonics to keep the test short.
FlightCase soft_inplane() {
  const std::string f = std::string(ROTA_EXAMPLES) + "/forward_flight/soft_inplane_baseline.yaml";
  return {replaced(read(f), "solution: {modes: 8, harmonics: 6}", "solution: {modes: 6, harmonics: 5}"), f};
}

// examples/hover/composite_two_cell_hover.yaml (two-cell AS4 box spar, swept-tip element) cut to
// 6 straight elements, its top wall at 20 deg (a bending-torsion coupling whose derivative is not
// zero by symmetry), with the forward-flight block of the soft-in-plane
// example (propulsive, mu = 0.3) on 6 modes and 4 harmonics.
FlightCase composite_two_cell() {
  const std::string f = std::string(ROTA_EXAMPLES) + "/hover/composite_two_cell_hover.yaml";
  std::string t = read(f);
  t = replaced(t, "top:    [{material: as4, thickness: 0.001, angle: 0, repeat: 5}]",
               "top:    [{material: as4, thickness: 0.001, angle: 20, repeat: 5}]");
  t = replaced(t, "  elements: 11\n", "  elements: 6\n");
  t = replaced(t, "hover: {ct_over_sigma: 0.07, inflow: momentum}\n", "");
  t = replaced(t, "stability: {method: full, axial: kept}\nmodes: {count: 8}\n",
               "flight: {advance_ratio: 0.3, weight_coefficient: 0.005, flat_plate_area_ratio: 0.01, trim: propulsive}\n"
               "solution: {modes: 6, harmonics: 4}\n");
  return {t, f};
}

// The largest difference of two derivative sets, each output relative to its own size, but at
// least 1e-2 of the largest of its group (an output that barely moves, as C_T held by the trim
// does, is compared on the group's scale): the trim (controls, inflow, C_T, flapping, all
// rad or coefficients of order 0.01-0.1), the hub loads, the objective.
double relative_difference(const flight::FlightOutputs& a, const flight::FlightOutputs& b, bool print = false) {
  const Eigen::VectorXd x = a.vector(), y = b.vector();
  const int groups[][2] = {{0, 8}, {8, 20}, {20, 21}};
  double worst = 0.0;
  for (const auto& g : groups) {
    const double gmax = y.segment(g[0], g[1] - g[0]).cwiseAbs().maxCoeff();
    for (int i = g[0]; i < g[1]; ++i) {
      const double d = std::abs(x(i) - y(i)) / std::max({std::abs(y(i)), 1e-2 * gmax, 1e-300});
      if (print)
        std::printf("    %-18s %15.8e %15.8e  %.2e\n", flight::FlightOutputs::names()[i].c_str(), x(i), y(i), d);
      worst = std::max(worst, d);
    }
  }
  return worst;
}

flight::FlightSensitivity sensitivities(const flight::ForwardFlightResult& base, const FlightCase& fc,
                                          const std::vector<flight::DesignParameter>& ps,
                                          flight::SensitivityMethod m) {
  flight::SensitivityOptions o;
  o.method = m;
  o.flight = fc.options();
  // re-solves' step: 3 x the direct method's (the default is 10). The central differences'
  // truncation dominates the comparison and falls with the step squared (tip sweep, largest
  // relative difference: 7.7e-4, 2.1e-4, 6.5e-5, 3.5e-5 at factors 20, 10, 5, 3); the re-solves
  // converge to their round-off floor, so the smaller step costs no accuracy.
  o.resolve_step_factor = 3.0;
  return flight::flight_sensitivities(base, ps, o);
}

// The four methods on one design and its parameters: direct-fixed-basis against fixed-basis
// re-solves and direct (basis rebuilt) against rebuilt-basis re-solves to 2e-4 (each output
// relative to its size, or to 1e-2 of its group's largest: the differences' truncation and the
// re-solves' tolerance; measured at most 3.5e-5, on a hub-load component 1000 x smaller than the
// largest, against fixed-basis re-solves that converge slowly); the fixed basis against the
// rebuilt one is reported and bounded (the fixed-basis approximation, docs/theory-sensitivities.md).
void compare_methods(const FlightCase& fc, const std::vector<flight::DesignParameter>& ps, double fixed_vs_rebuilt) {
  const flight::ForwardFlightResult base = fc.solve();
  using M = flight::SensitivityMethod;
  const auto direct = sensitivities(base, fc, ps, M::direct_fixed_basis);
  const auto direct_rebuilt = sensitivities(base, fc, ps, M::direct);
  const auto fixed = sensitivities(base, fc, ps, M::fixed_basis_fd);
  const auto rebuilt = sensitivities(base, fc, ps, M::rebuilt_basis_fd);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    SCOPED_TRACE(ps[k].name);
    const flight::FlightOutputs& d = direct.parameters[k].derivative;
    const flight::FlightOutputs& dr = direct_rebuilt.parameters[k].derivative;
    std::printf("  %s: direct-fixed-basis vs fixed-basis re-solves\n", ps[k].name.c_str());
    const double e_fixed = relative_difference(d, fixed.parameters[k].derivative, true);
    std::printf("  %s: direct vs rebuilt-basis re-solves\n", ps[k].name.c_str());
    const double e_rebuilt = relative_difference(dr, rebuilt.parameters[k].derivative, true);
    std::printf("  %s: direct-fixed-basis vs direct\n", ps[k].name.c_str());
    const double e_basis = relative_difference(d, dr, true);
    std::printf("  %s: direct-fixed-basis/fixed-fd %.2e, direct/rebuilt-fd %.2e, fixed/rebuilt basis %.2e; seconds: direct-fixed-basis "
                "%.3f, direct %.3f, fixed-fd %.3f, rebuilt-fd %.3f\n",
                ps[k].name.c_str(), e_fixed, e_rebuilt, e_basis, direct.parameters[k].seconds,
                direct_rebuilt.parameters[k].seconds, fixed.parameters[k].seconds, rebuilt.parameters[k].seconds);
    EXPECT_LT(e_fixed, 2e-4);
    EXPECT_LT(e_rebuilt, 2e-4);
    EXPECT_LT(e_basis, fixed_vs_rebuilt);
    // the derivatives are not trivially zero: a 1 % change (a degree) moves the objective by 1e-3 of it
    const double scale = ps[k].value != 0.0 ? 0.01 * std::abs(ps[k].value) : 1.0;
    EXPECT_GT(std::abs(dr.objective) * scale, 1e-3 * direct.baseline.objective);
  }
}

}  // namespace

// EI_flap of the uniform soft-in-plane blade (6 modes + axial dofs). The fixed basis misses the
// change of the modes with EI_flap: up to 20 % on the smaller outputs, 0.2 % on the objective.
// The step's choice: steps 10 x smaller and larger change the direct derivative by less than 1e-4.
TEST(FlightSensitivity, StiffnessOfAUniformBladeMatchesReSolves) {
  const FlightCase fc = soft_inplane();
  const flight::DesignParameter p = fc.parameter("blade.stations.0.properties.EI_flap");
  compare_methods(fc, {p}, 0.3);
  const flight::ForwardFlightResult base = fc.solve();
  const auto d = sensitivities(base, fc, {p}, flight::SensitivityMethod::direct);
  for (double factor : {0.1, 10.0}) {
    flight::DesignParameter q = p;
    q.step = factor * difference_step(p);
    const auto other = sensitivities(base, fc, {q}, flight::SensitivityMethod::direct);
    EXPECT_LT(relative_difference(other.parameters[0].derivative, d.parameters[0].derivative), 1e-4) << factor;
  }
}

// Tip sweep and a ply angle of the two-cell composite blade: the fixed basis is no
// approximation here (the sweep's coupling changes the mode shapes: the hub loads' derivatives
// off by factors up to 20); the rebuilt-basis derivatives are those to use.
TEST(FlightSensitivity, TipSweepAndPlyAngleOfACompositeBladeMatchReSolves) {
  const FlightCase fc = composite_two_cell();
  compare_methods(fc, {fc.parameter("blade.tip.sweep_deg", 10.0), fc.parameter("sections.spar.walls.top.0.angle", 10.0)},
                  100.0);
}

// The wind-tunnel trim holds C_T = sigma (C_T / sigma) and zero first-harmonic flapping: with
// respect to the target C_T / sigma, dC_T = sigma exactly and the flapping does not move
// (1e-7: the residual differences' round-off); the controls do.
TEST(FlightSensitivity, WindTunnelTrimHoldsItsTargetsExactly) {
  FlightCase fc = soft_inplane();
  fc.text = replaced(fc.text, "  trim: propulsive\n", "  trim: {wind_tunnel: {ct_over_sigma: 0.07, shaft_deg: -4}}\n");
  const flight::ForwardFlightResult base = fc.solve();
  const auto s = sensitivities(base, fc, {fc.parameter("flight.trim.wind_tunnel.ct_over_sigma")},
                               flight::SensitivityMethod::direct);
  const flight::FlightOutputs& d = s.parameters[0].derivative;
  EXPECT_NEAR(d.thrust_coefficient, base.rotor.solidity, 1e-7 * base.rotor.solidity);
  EXPECT_LT(std::abs(d.flap_1c), 1e-7);
  EXPECT_LT(std::abs(d.flap_1s), 1e-7);
  EXPECT_GT(d.controls.collective, 0.5);  // rad per unit C_T/sigma: roughly 6 / a x 3 / 2 at mu 0.3
}

// A stiff blade on a central flap hinge with a spring (1F 1.05 /rev) is nearly the rigid blade of
// rigid_trim: the collective's derivative with respect to the weight coefficient in propulsive
// trim against the closed-form rigid trim's (central differences of rigid_trim), within 1 % (measured 0.12 %: the
// model's exact angles, the lift normal to the relative wind and reverse flow that the classical
// formulas linearize: cf. ForwardFlight.TrimmedThrustOfAStiffHingedBladeIsTheBladeElementThrust).
TEST(FlightSensitivity, CollectiveAgainstWeightOfARigidLikeBladeIsTheRigidTrims) {
  const std::string text = R"(rota: 1
units: SI
rotor: {blades: 4, radius: 5.0, rpm: 300}
blade:
  elements: 6
  stations: [{r: 0, properties: {EA: 1.0e11, GJ: 1.0e9, EI_flap: 1.0e10, EI_lag: 1.0e10, mass: 30, k_m1: 0.02, k_m2: 0.02}}]
  root: {flap_hinge: {spring: 126455}}
aero: {solidity: 0.07, lock_number: 6, reverse_flow: none}
flight:
  advance_ratio: 0.2
  weight_coefficient: 0.005
  flat_plate_area_ratio: 0.01
  trim: propulsive
solution: {modes: 3, harmonics: 4}
)";
  const FlightCase fc{text, "rigid_like.yaml"};
  const flight::ForwardFlightResult base = fc.solve();
  const flight::DesignParameter p = fc.parameter("flight.weight_coefficient");
  const auto s = sensitivities(base, fc, {p}, flight::SensitivityMethod::direct);
  const flight::FlightOutputs& d = s.parameters[0].derivative;
  // the rigid trim's inputs as solve_forward_flight makes them (untwisted blade)
  flight::RigidTrimInputs ri;
  ri.lift_slope = 2 * M_PI, ri.solidity = base.rotor.solidity, ri.lock_number = base.rotor.lock_number;
  const double h = 1e-6;
  flight::FlightCondition fp = base.condition, fm = base.condition;
  fp.helicopter.weight_coefficient += h, fm.helicopter.weight_coefficient -= h;
  const double rigid = (flight::rigid_trim(fp, ri).collective - flight::rigid_trim(fm, ri).collective) / (2 * h);
  std::printf("  d collective / d C_W: model %.5f, rigid trim %.5f rad (%.2f %%)\n", d.controls.collective, rigid,
              100 * (d.controls.collective / rigid - 1));
  EXPECT_NEAR(d.controls.collective, rigid, 0.01 * std::abs(rigid));
  // the trim's vertical balance C_T = sqrt((C_W cos a)^2 - C_Y^2) + C_D sin a (the helicopter
  // rolled to balance the lateral force C_Y), differentiated: exact to round-off. C_Y is small
  // (the roll a fraction of a degree) and its derivative is left out: 1e-5 relative.
  const double a = base.controls.shaft_angle, da = d.controls.shaft_angle;
  const double D = flight::drag_coefficient(base.condition, a);
  const double dD = (flight::drag_coefficient(base.condition, a + 1e-7) - flight::drag_coefficient(base.condition, a - 1e-7)) / 2e-7;
  const double cy = base.hub.mean(1) / (base.hub.mean(2) / base.thrust_coefficient), Wa = 0.005 * std::cos(a);
  const double v = std::sqrt(Wa * Wa - cy * cy);
  const double dct = Wa / v * (std::cos(a) - 0.005 * std::sin(a) * da) + dD * da * std::sin(a) + D * std::cos(a) * da;
  EXPECT_NEAR(d.thrust_coefficient, dct, 1e-5 * dct);
}
