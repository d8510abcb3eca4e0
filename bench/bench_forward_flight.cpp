// Timing of forward flight on the shipped two-cell composite blade
// (examples/composite_blade_two_cell.yaml) cut to 10 straight elements + 1 tip element, with the
// aero of examples/forward_flight/soft_inplane_baseline.yaml (solidity 0.07: chord 0.27 m, Lock
// number 5.5, a = 2 pi, C_d0 = 0.01) and a propulsive flight block set here (mu = 0.3,
// C_W = 0.005, f / (pi R^2) = 0.01, c.g. at the hub), 8 rotating modes, 6 harmonics:
//  - trim/threads:T: rota trim's whole solution (rigid start, hover reference and modes, coupled
//    Newton on harmonics + trim variables, hub loads, tip response), the 8 modes + every axial
//    dof as coordinates (the default basis); T = 1 the one-core target, T = 2 the azimuths of the
//    balance on two threads;
//  - floquet/threads:T: the Floquet exponents about that trimmed response, 24 coefficient samples
//    (the CLI's default), automatic RK4 steps;
//  - hb_vs_time_marching, on examples/forward_flight/soft_inplane_baseline.yaml: the response at
//    fixed (trimmed) controls on one basis, 8 modes + the axial dofs, by the harmonic balance
//    (6 harmonics, Newton from zero response, the inflow from momentum) and by time marching from
//    rest (generalized-alpha, 252 steps per rev, implicit because of the stiff axial dofs; the
//    periodicity tolerance tightened by decades, each march going on from where the last stopped,
//    until its 4/rev hub loads are as accurate as the balance's; the time is that of all the
//    marching); the reference is a 12-harmonic balance. shooting:0 the plain march, slow: the
//    lightly damped 3L mode takes hundreds of revolutions to die out (minutes of marching);
//    shooting:1 the periodic state by shooting (Newton on the state at psi = 0), each tolerance's
//    solve started from the last. Counters: each method's 4/rev error (relative to the 4/rev
//    amplitude), revolutions, times and their ratio.
//  - sensitivity/parameters:P: the derivatives of the trim, C_T, the 4/rev hub loads and the
//    objective of that trimmed composite blade (the `trim` case above) by the direct method
//    (flight_sensitivity.hpp) with respect to P parameters of the structure and the flight
//    (tip sweep, tip anhedral, C_W, f / (pi R^2)): the Jacobian once, then per parameter two
//    blade models and four balance evaluations. Counters: setup (the Jacobian) and the time per
//    parameter; the time per additional parameter is the slope between P = 1 and P = 4.
//  - sensitivity_ply: one ply angle (the top wall's, through the case text and the section
//    analysis, as `rota trim --sensitivity` does it): the section re-analyses included.
// Targets (one core): trim under 0.5 s, Floquet under 0.3 s, the balance 20 x faster
// than marching at the same 4/rev accuracy.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>

#include "rota/flight/flight_sensitivity.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/flight/time_marching.hpp"
#include "rota/input/aero_case.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"

namespace {

using namespace rota;

// The benchmark blade from a case of the two-cell blade's file: 10 straight elements, the
// forward-flight baseline's aerodynamics.
beam::StructuralCase benchmark_blade(const input::Case& file) {
  input::BladeSpec spec = input::required_blade(file);
  spec.blade.elements = 10;
  beam::StructuralCase s = input::structural_case(file, spec);
  input::AeroSpec a;
  a.aero.enabled = true;
  a.aero.airfoil.lift_slope = 2.0 * M_PI;
  a.aero.airfoil.drag_coefficient = 0.01;
  a.solidity = 0.07;
  a.lock_number = 5.5;
  input::enable_aero(s, a);
  return s;
}

const beam::StructuralCase& composite_case() {
  static const beam::StructuralCase c =
      benchmark_blade(input::load_case(std::string(ROTA_SOURCE_DIR) + "/examples/composite_blade_two_cell.yaml"));
  return c;
}

flight::FlightCondition propulsive() {
  flight::FlightCondition fc;
  fc.advance_ratio = 0.3;
  fc.trim = flight::TrimKind::propulsive;
  fc.helicopter.weight_coefficient = 0.005;
  fc.helicopter.flat_plate_area_ratio = 0.01;
  return fc;
}

flight::ForwardFlightOptions options(bool axial_dofs, int harmonics = 6) {
  flight::ForwardFlightOptions o;
  o.basis.modes = 8;
  o.basis.axial_dofs = axial_dofs;
  o.harmonics = harmonics;
  return o;
}

const flight::ForwardFlightResult& trimmed() {
  static const flight::ForwardFlightResult r =
      flight::solve_forward_flight(composite_case(), propulsive(), options(true));
  return r;
}

// The ratio's case: the soft-in-plane hingeless baseline of examples/forward_flight (its flight
// block: propulsive, mu = 0.3), trimmed on 8 modes alone (axial_dofs = false). On the composite
// blade the modes-alone basis has no periodic solution to find (the spurious tension of a linear
// foreshortening with its EA: neither the trim nor the response at given controls converges).
struct FlightCase {
  beam::StructuralCase structure;
  flight::FlightCondition condition;
};
const FlightCase& soft_case() {
  static const FlightCase c = [] {
    const input::Case file =
        input::load_case(std::string(ROTA_SOURCE_DIR) + "/examples/forward_flight/soft_inplane_baseline.yaml");
    const input::BladeSpec spec = input::required_blade(file);
    return FlightCase{input::aeroelastic_case(file, spec), *spec.flight.flight};
  }();
  return c;
}
const flight::ForwardFlightResult& soft_trimmed() {
  static const flight::ForwardFlightResult r =
      flight::solve_forward_flight(soft_case().structure, soft_case().condition, options(true));
  return r;
}

void BM_trim(benchmark::State& state) {
  flight::ForwardFlightResult r;
  flight::ForwardFlightOptions o = options(true, 6);
  o.threads = int(state.range(0));
  for (auto _ : state) {
    r = flight::solve_forward_flight(composite_case(), propulsive(), o);
    benchmark::DoNotOptimize(r.hub.mean(2));
  }
  state.counters["iterations"] = r.iterations;
  state.counters["coordinates"] = r.blade->modes();
  state.counters["ct_over_sigma"] = r.ct_over_sigma;
  state.counters["hub_4p_Fz"] = r.hub.harmonic(4).amplitude()(2);
}

void BM_floquet(benchmark::State& state) {
  const flight::ForwardFlightResult& t = trimmed();
  flight::ModalBlade blade = *t.blade;
  flight::FloquetOptions o;
  o.coefficient_samples = 24;
  o.threads = int(state.range(0));
  flight::FloquetResult r;
  for (auto _ : state) {
    r = flight::floquet_stability(blade, t.controls, t.condition.advance_ratio, t.response, o);
    benchmark::DoNotOptimize(r.exponents.front().s);
  }
  state.counters["steps"] = r.steps_per_rev;
  state.counters["evaluations"] = r.evaluations;
  state.counters["least_damped_re"] = r.exponents.front().s.real();
}

// The 4/rev hub loads (cos and sin of the six components) and their error against a reference,
// relative to the reference's 4/rev amplitude (2-norm over all twelve numbers).
Eigen::Matrix<double, 12, 1> four_per_rev(const flight::HubLoads& h) {
  Eigen::Matrix<double, 12, 1> v;
  v << h.harmonic(4).cosine, h.harmonic(4).sine;
  return v;
}
double relative_error(const flight::HubLoads& h, const Eigen::Matrix<double, 12, 1>& ref) {
  // forces and moments on one scale: the moments over R
  const double R = soft_case().structure.rotor.radius;
  Eigen::Matrix<double, 12, 1> w = Eigen::Matrix<double, 12, 1>::Ones();
  w.segment<3>(3).setConstant(1.0 / R), w.segment<3>(9).setConstant(1.0 / R);
  return (four_per_rev(h) - ref).cwiseProduct(w).norm() / ref.cwiseProduct(w).norm();
}

struct BalanceRun {
  flight::HubLoads hub;
  flight::Controls controls;
  int iterations = 0;
};

// The balance at the controls of the trim (only the inflow, from momentum, as trim variable).
BalanceRun balance(flight::ModalBlade& blade, int harmonics, double tolerance = 1e-9) {
  const flight::ForwardFlightResult& t = soft_trimmed();
  flight::FlightCondition fc = t.condition;
  fc.trim = flight::TrimKind::controls;
  fc.given = t.controls;
  fc.shaft_angle = t.controls.shaft_angle;
  flight::ForwardFlightOptions o = options(true, harmonics);
  o.continuation = false;
  o.tolerance = tolerance;
  const int nb = soft_case().structure.rotor.blades;
  const flight::HarmonicBalance hb(blade.modes(), harmonics, flight::default_azimuths(harmonics, nb), nb);
  Eigen::VectorXd Y = Eigen::VectorXd::Zero(hb.size());
  BalanceRun r;
  r.controls = t.controls;
  const flight::CoupledSolution s = flight::solve_coupled(blade, fc, hb, Y, r.controls, o);
  r.hub = flight::hub_loads(s.last.root, nb, 8);
  r.iterations = s.iterations;
  return r;
}

double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

void BM_hb_vs_time_marching(benchmark::State& state) {
  const flight::ForwardFlightResult& t = soft_trimmed();
  flight::ModalBlade blade = *t.blade;
  const BalanceRun ref = balance(blade, 12, 1e-11);
  const Eigen::Matrix<double, 12, 1> r4 = four_per_rev(ref.hub);
  double t_hb = 0.0, t_tm = 0.0, e_hb = 0.0, e_tm = 0.0, tol_tm = 0.0;
  int revolutions = 0, hb_iterations = 0;
  for (auto _ : state) {
    auto a = std::chrono::steady_clock::now();
    const BalanceRun b = balance(blade, 6);
    t_hb = seconds(a);
    e_hb = relative_error(b.hub, r4);
    hb_iterations = b.iterations;
    std::printf("  harmonic balance: %.4f s, %d iterations, 4/rev error %.2e\n", t_hb, hb_iterations, e_hb);
    std::fflush(stdout);
    // marching at the balance's controls (its momentum inflow), from rest, until a revolution
    // repeats the last to the tolerance; while its 4/rev loads are less accurate than the
    // balance's, the march goes on (from where it stopped) to a tolerance ten times tighter
    t_tm = 0.0, revolutions = 0;
    flight::FourierSeries from;
    double e_last = INFINITY;
    for (double tol = 1e-3; tol >= 1e-12; tol *= 0.1) {
      flight::TimeMarchingOptions to;
      to.harmonics = 12;  // the state handed on to the next, tighter march
      to.load_samples = flight::default_azimuths(6, soft_case().structure.rotor.blades);
      to.tolerance = tol;
      to.max_revolutions = 2000;
      to.scheme = flight::TimeScheme::newmark;  // implicit: the axial dofs are coordinates
      to.steps_per_rev = 252;
      to.solver = state.range(0) == 1 ? flight::PeriodicSolver::shooting : flight::PeriodicSolver::march;
      a = std::chrono::steady_clock::now();
      const flight::TimeMarchingResult tm =
          revolutions == 0 ? flight::march_to_periodic(blade, b.controls, t.condition.advance_ratio,
                                                         Eigen::VectorXd::Zero(blade.modes()), to)
                           : flight::march_to_periodic(blade, b.controls, t.condition.advance_ratio, from, to);
      t_tm += seconds(a);
      from = tm.response;
      e_tm = relative_error(flight::hub_loads(tm.root, soft_case().structure.rotor.blades, 8), r4);
      revolutions += tm.revolutions, tol_tm = tol;
      std::printf("  time marching to tolerance %.0e: %d revolutions in all, %.2f s in all, 4/rev error %.2e\n", tol,
                  revolutions, t_tm, e_tm);
      std::fflush(stdout);
      if (e_tm <= e_hb) break;
      if (std::abs(e_tm - e_last) < 0.01 * e_last) {  // a tighter periodicity no longer changes the loads
        std::printf("  time marching: the 4/rev loads settled %.2e away from the balance's; stopped\n", e_tm);
        break;
      }
      e_last = e_tm;
    }
    state.SetIterationTime(t_hb + t_tm);
  }
  state.counters["hb_s"] = t_hb;
  state.counters["hb_iterations"] = hb_iterations;
  state.counters["hb_4p_error"] = e_hb;
  state.counters["tm_s"] = t_tm;
  state.counters["tm_revolutions"] = revolutions;
  state.counters["tm_tolerance"] = tol_tm;
  state.counters["tm_4p_error"] = e_tm;
  state.counters["tm_over_hb"] = t_tm / t_hb;
  std::printf("hb vs time marching (soft-in-plane baseline, 8 modes + axial dofs, generalized-alpha 252 steps/rev): hb %.4f s (4/rev error %.2e), time marching %.3f s "
              "(%d revolutions, tolerance %.0e, 4/rev error %.2e): ratio %.1f\n",
              t_hb, e_hb, t_tm, revolutions, tol_tm, e_tm, t_tm / t_hb);
}

// Parameters of the composite case's design, each a family through the structure or the flight.
flight::DesignParameter design_parameter(const std::string& name, double value,
                                           std::function<void(flight::DesignPoint&, double)> set) {
  flight::DesignParameter p;
  p.name = name, p.value = value, p.zero_scale = 10.0;
  p.at = [set](double v) {
    flight::DesignPoint d{composite_case(), propulsive()};
    set(d, v);
    return d;
  };
  return p;
}

std::vector<flight::DesignParameter> composite_parameters(int count) {
  std::vector<flight::DesignParameter> all = {
      design_parameter("blade.tip.sweep_deg", 0.0, [](flight::DesignPoint& d, double v) { d.structure.blade.tip.sweep_deg = v; }),
      design_parameter("blade.tip.anhedral_deg", 0.0,
                       [](flight::DesignPoint& d, double v) { d.structure.blade.tip.anhedral_deg = v; }),
      design_parameter("flight.weight_coefficient", 0.005,
                       [](flight::DesignPoint& d, double v) { d.flight.helicopter.weight_coefficient = v; }),
      design_parameter("flight.flat_plate_area_ratio", 0.01,
                       [](flight::DesignPoint& d, double v) { d.flight.helicopter.flat_plate_area_ratio = v; })};
  all.resize(count, all.front());
  return all;
}

void BM_sensitivity(benchmark::State& state) {
  const flight::ForwardFlightResult& t = trimmed();
  const std::vector<flight::DesignParameter> ps = composite_parameters(int(state.range(0)));
  flight::SensitivityOptions o;
  o.flight = options(true);
  flight::FlightSensitivity s;
  for (auto _ : state) {
    s = flight::flight_sensitivities(t, ps, o);
    benchmark::DoNotOptimize(s.parameters.back().derivative.objective);
  }
  state.counters["setup_s"] = s.setup_seconds;
  state.counters["per_parameter_s"] = (s.seconds - s.setup_seconds) / double(ps.size());
  state.counters["dJ_dsweep"] = s.parameters.front().derivative.objective;
}

void BM_sensitivity_ply(benchmark::State& state) {
  const flight::ForwardFlightResult& t = trimmed();
  const std::string file = std::string(ROTA_SOURCE_DIR) + "/examples/composite_blade_two_cell.yaml";
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = "sections.spar.walls.top.0.angle";
  flight::DesignParameter p;
  p.name = path, p.value = input::parameter_value(text, file, path), p.zero_scale = 10.0;
  p.at = [&](double v) {
    return flight::DesignPoint{benchmark_blade(input::parse_case(input::with_parameter(text, file, path, v), file)),
                                 propulsive()};
  };
  flight::SensitivityOptions o;
  o.flight = options(true);
  flight::FlightSensitivity s;
  for (auto _ : state) {
    s = flight::flight_sensitivities(t, {p}, o);
    benchmark::DoNotOptimize(s.parameters.back().derivative.objective);
  }
  state.counters["per_parameter_s"] = s.parameters.front().seconds;
  state.counters["dJ_dply_deg"] = s.parameters.front().derivative.objective;
}

}  // namespace

BENCHMARK(BM_sensitivity)->Arg(1)->Arg(4)->ArgName("parameters")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_sensitivity_ply)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_trim)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_floquet)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_hb_vs_time_marching)->Arg(1)->Arg(0)->ArgName("shooting")->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
