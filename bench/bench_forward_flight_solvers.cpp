// Timing of the forward-flight solvers on the shipped two-cell composite blade
// (examples/composite_blade_two_cell.yaml) cut to 10 straight elements + 1 tip element, with a
// BO-105-like aero (chord 0.27 m, Lock number 5.5), 8 rotating modes about the in-vacuo
// equilibrium, mu = 0.3 under fixed controls:
//  - floquet_mu03/samples:S: the Floquet exponents about a small periodic response (1/rev flap and
//    lag), automatic RK4 steps per rev, the blade linearized at every RK4 node (S = 0) or at S
//    azimuths with A interpolated (FloquetOptions::coefficient_samples); counters: steps,
//    evaluations with derivatives, the least damped real part;
//  - evaluate: one ModalBlade::evaluate without and with K, C, M, for the 8 modes alone and with
//    the 22 axial dofs as coordinates (where Floquet's time goes);
//  - march_one_revolution: one revolution of time marching (a lightly damped lag mode needs
//    tens to hundreds of them to settle; counters: steps, evaluations, those with M).
// Target: Floquet under 0.3 s on one core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "rota/flight/floquet.hpp"
#include "rota/flight/time_marching.hpp"
#include "rota/input/aero_case.hpp"
#include "rota/structure/static_equilibrium.hpp"
#include "../tests/example_blades.hpp"
#include "rota/input/blade_case.hpp"

namespace {

using namespace rota;

constexpr double kDeg = M_PI / 180.0;
constexpr int kModes = 8;

const beam::StructuralCase& composite_case() {
  static const beam::StructuralCase c = test::example_composite_blade("composite_blade_two_cell.yaml", 10);
  return c;
}

flight::ModalBasis basis(bool axial_dofs) {
  beam::StructuralCase vacuum = composite_case();
  vacuum.aero.enabled = false;
  const beam::BladeModel structure(vacuum);
  flight::ModalBasisOptions o;
  o.modes = kModes;
  o.axial_dofs = axial_dofs;
  return flight::build_modal_basis(structure, structure::solve_static(structure).q, o);
}

// A fresh modal blade (evaluate() changes its pitch and azimuth: one per benchmark), its basis the
// 8 modes alone or with the axial dofs as coordinates (ModalBasisOptions::axial_dofs).
flight::ModalBlade modal_blade(bool axial_dofs) {
  static const flight::ModalBasis bases[2] = {basis(false), basis(true)};
  return flight::ModalBlade(beam::BladeModel(composite_case()), bases[axial_dofs ? 1 : 0]);
}

flight::Controls controls() {
  flight::Controls u;
  u.collective = 8.0 * kDeg, u.cyclic_cos = 1.5 * kDeg, u.cyclic_sin = -4.0 * kDeg;
  u.shaft_angle = -3.0 * kDeg, u.inflow = 0.03;
  return u;
}

// A small periodic response: a 1/rev on the first two modes (lag and flap of this blade).
flight::FourierSeries response(int coordinates) {
  flight::FourierSeries y(coordinates, 2);
  y.coefficients(0, 1) = 0.01, y.coefficients(1, 0) = 0.02, y.coefficients(1, 2) = -0.01;
  return y;
}

void BM_floquet_mu03(benchmark::State& state) {
  flight::ModalBlade blade = modal_blade(false);
  const flight::FourierSeries y = response(blade.modes());
  flight::FloquetOptions o;
  o.coefficient_samples = int(state.range(0));
  flight::FloquetResult r;
  for (auto _ : state) {
    r = flight::floquet_stability(blade, controls(), 0.3, y, o);
    benchmark::DoNotOptimize(r.exponents.front().s);
  }
  state.counters["steps"] = r.steps_per_rev;
  state.counters["evaluations"] = r.evaluations;
  state.counters["least_damped_re"] = r.exponents.front().s.real();
}

void BM_evaluate(benchmark::State& state) {
  flight::ModalBlade blade = modal_blade(state.range(1) == 1);
  const flight::FourierSeries y = response(blade.modes());
  const bool derivatives = state.range(0) == 1;
  double psi = 0.0;
  for (auto _ : state) {
    psi += 0.01;
    benchmark::DoNotOptimize(
        blade.evaluate(controls(), 0.3, psi, y.value(psi), y.rate(psi), y.acceleration(psi), derivatives).f(0));
  }
}

void BM_march_one_revolution(benchmark::State& state) {
  flight::ModalBlade blade = modal_blade(state.range(0) == 1);
  flight::TimeMarchingOptions o;
  o.tolerance = INFINITY;  // stop after one revolution
  flight::TimeMarchingResult r;
  for (auto _ : state) {
    r = flight::march_to_periodic(blade, controls(), 0.3, response(blade.modes()), o);
    benchmark::DoNotOptimize(r.response.coefficients(0, 0));
  }
  state.counters["steps"] = r.steps_per_rev;
  state.counters["evaluations"] = r.evaluations;
  state.counters["with_M"] = r.mass_updates;
}

}  // namespace

BENCHMARK(BM_floquet_mu03)->Arg(0)->Arg(12)->Arg(24)->Arg(48)->ArgName("samples")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_evaluate)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"derivatives", "axial_dofs"})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_march_one_revolution)->Arg(0)->ArgName("axial_dofs")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
