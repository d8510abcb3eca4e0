// `rota trim` and `rota floquet`: forward flight. The coupled trim and periodic response by
// harmonic balance, the hub loads and the tip response; `floquet` adds the stability about it;
// `--method time-marching` re-solves the response at the trimmed controls by marching in azimuth;
// `--sensitivity PATH` adds the derivatives of the trim and hub loads by case numbers.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <optional>

#include "rota/beam/blade_model.hpp"
#include "cmd_common.hpp"
#include "progress.hpp"
#include "sweep_analyses.hpp"
#include "rota/flight/flight_sensitivity.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/flight/marched_response.hpp"
#include "rota/flight/time_marching.hpp"
#include "rota/flight/trim_equations.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/json_text.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/flight_output.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"
#include "rota/output/sensitivity_output.hpp"

namespace rota::app {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr std::size_t kPrintedExponents = 12;
const char* const kLoadNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

void print_flight(const BladeRun& run, const flight::ForwardFlightResult& r, const flight::FloquetResult* fl,
                  const std::string& method) {
  print_blade_header(fl ? "Forward flight and Floquet stability" : "Forward flight", run);
  const flight::Controls& u = r.controls;
  std::cout << fmt::format("Condition: mu = {:.4f}; rotor: solidity {:.4f}, Lock number {:.3f}\n",
                           r.condition.advance_ratio, r.rotor.solidity, r.rotor.lock_number);
  std::cout << fmt::format("Solution: {}, {} modes + {} axial dofs, {} harmonics, {} azimuths, {} Newton iterations\n",
                           method, r.blade->basis().mode_count, r.blade->basis().size() - r.blade->basis().mode_count,
                           r.harmonics, r.azimuths, r.iterations);
  std::cout << fmt::format("Trim: collective {:.4f} deg, cyclic cos {:.4f} deg, cyclic sin {:.4f} deg, shaft "
                           "{:.4f} deg, inflow {:.5f}\n",
                           u.collective / kDeg, u.cyclic_cos / kDeg, u.cyclic_sin / kDeg, u.shaft_angle / kDeg, u.inflow);
  std::cout << fmt::format("      C_T {:.5e}, C_T/sigma {:.5f}; tip flapping 1c {:.5f}, 1s {:.5f} rad\n",
                           r.thrust_coefficient, r.ct_over_sigma, r.flap_1c, r.flap_1s);
  if (r.condition.trim == flight::TrimKind::propulsive)
    std::cout << fmt::format("      roll (lateral tilt, advancing side down) {:.4f} deg\n",
                             flight::lateral_tilt(r.condition, u.shaft_angle, output::hub_coefficients(r)) / kDeg);
  const int nb = r.hub.blades;
  const flight::HubLoadHarmonic& h = r.hub.harmonic(nb);
  std::cout << fmt::format("\n{}/rev hub loads (fixed frame; nondimensional by m0 Omega^2 R^2 and m0 Omega^2 R^3, "
                           "m0 = {:.4g}):\n", nb, r.reference_mass_per_length);
  std::cout << fmt::format("{:>4} {:>14} {:>14} {:>14} {:>14}\n", "", "cos", "sin", "amplitude", "nondim");
  for (int k = 0; k < 6; ++k) {
    const double s = k < 3 ? r.force_scale : r.moment_scale;
    std::cout << fmt::format("{:>4} {:>14.6g} {:>14.6g} {:>14.6g} {:>14.6e}\n", kLoadNames[k], h.cosine(k), h.sine(k),
                             h.amplitude()(k), h.amplitude()(k) / s);
  }
  std::cout << fmt::format("vibration objective J = {:.6e}\n", flight::vibration_objective(r));
  if (!fl) return;
  std::cout << fmt::format("\nFloquet stability ({} {} steps per rev): characteristic exponents per rev, least damped first\n",
                           fl->steps_per_rev, fl->integrator == "magnus" ? "Magnus" : "RK4");
  if (fl->requested_steps_per_rev > 0)
    std::cout << fmt::format("(refined from the {} steps asked: the Liouville check failed there)\n",
                             fl->requested_steps_per_rev);
  std::cout << fmt::format("{:>5} {:>6} {:>12} {:>12} {:>10}\n", "index", "label", "real", "imag", "zeta");
  for (std::size_t i = 0; i < fl->exponents.size() && i < kPrintedExponents; ++i) {
    const flight::FloquetExponent& e = fl->exponents[i];
    std::cout << fmt::format("{:>5} {:>6} {:>12.5f} {:>12.5f} {:>10.5f}{}\n", i + 1, e.label, e.s.real(), e.s.imag(),
                             e.damping_ratio,
                             !e.resolved ? "  unresolved: Re only a bound (multiplier below 1e-13 of the largest)"
                             : e.unstable() ? "  UNSTABLE"
                                            : "");
  }
  std::cout << (fl->stable() ? "\nThe blade is stable.\n" : "\nThe blade is UNSTABLE (a real part > 0).\n");
}

// A number of the case (or a tied list of them, input/case_edit.hpp) as a design parameter: each
// value re-reads the whole edited case, so that everything derived from it (a section's
// stiffness, the Lock number's air density) follows. A bad path throws InputError here.
flight::DesignParameter case_parameter(const BladeRun& run, const std::string& spec) {
  const std::string file = run.c.file;
  flight::DesignParameter p;
  p.name = spec;
  p.value = input::parameter_value(run.text, file, spec);
  // degrees (`..._deg`, ply `angle`): where the value is 0 the step is 1e-4 x 10 deg
  const std::string last = spec.substr(spec.find_last_of('.') + 1);
  if (last == "angle" || (last.size() > 4 && last.compare(last.size() - 4, 4, "_deg") == 0)) p.zero_scale = 10.0;
  p.at = [text = run.text, file, spec](double value) {
    const BladeRun r = parse_blade_run(input::with_parameter(text, file, spec, value), file);
    return flight::DesignPoint{input::aeroelastic_case(r.c, r.spec), *r.spec.flight.flight};
  };
  return p;
}

void print_sensitivities(const flight::FlightSensitivity& s) {
  std::cout << fmt::format("\nSensitivities ({}; controls in rad, hub loads N_b/rev nondimensional), per unit of "
                           "each parameter p1, p2, ...:\n",
                           flight::sensitivity_method_name(s.method));
  const std::vector<std::string>& names = flight::FlightOutputs::names();
  std::cout << fmt::format("{:>18} {:>14}", "output", "value");
  for (std::size_t j = 0; j < s.parameters.size(); ++j) std::cout << fmt::format(" {:>14}", fmt::format("d/dp{}", j + 1));
  std::cout << "\n";
  const Eigen::VectorXd base = s.baseline.vector();
  std::vector<Eigen::VectorXd> d;
  for (const flight::ParameterSensitivity& p : s.parameters) d.push_back(p.derivative.vector());
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::cout << fmt::format("{:>18} {:>14.6e}", names[i], base(Eigen::Index(i)));
    for (const Eigen::VectorXd& v : d) std::cout << fmt::format(" {:>14.6e}", v(Eigen::Index(i)));
    std::cout << "\n";
  }
  for (std::size_t j = 0; j < s.parameters.size(); ++j) {
    const flight::ParameterSensitivity& p = s.parameters[j];
    std::cout << fmt::format("p{}: {} = {:g} (step {:.3g}, {:.2f} s)\n", j + 1, p.name, p.value, p.step, p.seconds);
    if (p.difference != "central")
      std::cout << fmt::format("    {} difference (second order, one-sided): {}\n", p.difference, p.difference_reason);
  }
}

int run_flight(const FlightOptions& o, bool floquet) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  if (!run.spec.flight.flight)
    throw InputError(SourceLocation{o.case_file, 0, 0},
                     "the case has no `flight` block (advance ratio, helicopter, trim): `rota trim` needs one");
  std::vector<flight::DesignParameter> params;  // before the solution: a bad path is reported at once
  for (const std::string& spec : o.sensitivities) params.push_back(case_parameter(run, spec));
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);  // checked before anything is computed
  run.structure = input::aeroelastic_case(run.c, run.spec);
  note_model_size(beam::BladeModel(run.structure).dofs());

  flight::ForwardFlightOptions fo = run.spec.flight.solution;
  fo.progress = [](const std::string& line) { spdlog::info("{}", line); };
  fo.threads = o.threads;
  spdlog::info("forward flight: coupled trim and response by harmonic balance");
  flight::ForwardFlightResult r = flight::solve_forward_flight(run.structure, *run.spec.flight.flight, fo);
  for (const std::string& w : flight::flight_warnings(r)) spdlog::warn("{}", w);
  std::optional<flight::FlightSensitivity> sens;
  if (!params.empty()) {
    // of the harmonic-balance solution (before a time-marching response replaces it)
    flight::SensitivityOptions so;
    so.method = flight::sensitivity_method(o.sensitivity_method);
    so.flight = fo;
    so.progress = fo.progress;
    spdlog::info("sensitivities to {} parameters ({})", params.size(), o.sensitivity_method);
    sens = flight::flight_sensitivities(r, params, so);
  }
  std::string method = "harmonic balance";
  std::optional<numerics::Convergence> periodicity;  // of the time-marching response
  if (o.method == "time-marching") {
    // the response again, at the trimmed controls, by marching from the rest state
    const flight::PeriodicSolver solver =
        o.periodic_solver == "march" ? flight::PeriodicSolver::march : flight::PeriodicSolver::shooting;
    flight::TimeMarchingOptions to = flight::time_marching_defaults(r, solver);
    to.progress = [](int rev, double err) { spdlog::info("  revolution {:3d}  periodicity {:.2e}", rev, err); };
    spdlog::info("time marching at the trimmed controls ({})", o.periodic_solver);
    const flight::TimeMarchingResult tm = flight::replace_response_by_time_marching(r, to);
    periodicity = tm.convergence;
    method = o.periodic_solver == "march"
                 ? fmt::format("time marching ({} revolutions, {} steps per rev)", tm.revolutions, tm.steps_per_rev)
                 : fmt::format("time marching, shooting ({} Newton steps, {} revolutions, {} steps per rev)",
                               tm.shooting_iterations, tm.revolutions, tm.steps_per_rev);
  }
  std::optional<flight::FloquetResult> fl;
  if (floquet) {
    flight::FloquetOptions fopt;
    fopt.steps_per_rev = run.spec.flight.floquet_steps;
    fopt.coefficient_samples = run.spec.flight.floquet_samples;
    fopt.integrator = run.spec.flight.floquet_integrator;
    fopt.integration_progress = progress_reporter("monodromy");
    fopt.progress = progress_reporter("floquet");
    fopt.threads = o.threads;
    spdlog::info("Floquet stability about the periodic response");
    fl = flight::floquet_stability(*r.blade, r.controls, r.condition.advance_ratio, r.response, fopt);
    if (!fl->integrator_fallback.empty())
      spdlog::warn("Floquet: the Magnus integrator failed ({}); RK4 took over", fl->integrator_fallback);
    if (fl->requested_steps_per_rev > 0)
      spdlog::warn("Floquet: {} RK4 steps per rev fail the Liouville check; refined to {}", fl->requested_steps_per_rev,
                   fl->steps_per_rev);
  }
  const flight::FloquetResult* flp = fl ? &*fl : nullptr;
  input::Json body = output::flight_result_json(r, flp);
  body["method"] = method;
  if (periodicity) body["periodicity_convergence"] = output::convergence_json(*periodicity);
  if (sens) body["sensitivities"] = output::sensitivity_json(*sens);
  const input::Json doc = result_document(floquet ? "floquet" : "trim", run, seconds_since(t0), body);
  output::require_finite(doc);
  if (!o.json) print_flight(run, r, flp, method);
  if (!o.json && sens) print_sensitivities(*sens);
  if (out) {
    output::write_flight_csvs(out->path(), r, flp);
    if (sens) output::write_sensitivity_csv(out->path(), *sens);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_blade_plots(out->path(), "flight");
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

study::SweepPoint flight_point(const BladeRun& run, bool floquet) {
  if (!run.spec.flight.flight) throw ConvergenceError("the case has no `flight` block");
  const flight::ForwardFlightResult r =
      flight::solve_forward_flight(run.structure, *run.spec.flight.flight, run.spec.flight.solution);
  study::SweepPoint p;
  const flight::Controls& u = r.controls;
  p.scalars = {{"collective_deg", u.collective / kDeg}, {"cyclic_cos_deg", u.cyclic_cos / kDeg},
               {"cyclic_sin_deg", u.cyclic_sin / kDeg}, {"shaft_angle_deg", u.shaft_angle / kDeg},
               {"inflow", u.inflow},                     {"ct_over_sigma", r.ct_over_sigma}};
  const flight::Load6 a = r.hub.harmonic(r.hub.blades).amplitude();
  for (int k = 0; k < 6; ++k)
    p.scalars.push_back({std::string(kLoadNames[k]) + "_nbrev", a(k) / (k < 3 ? r.force_scale : r.moment_scale)});
  p.scalars.push_back({"objective", flight::vibration_objective(r)});
  if (!floquet) return p;
  flight::FloquetOptions fo;
  fo.steps_per_rev = run.spec.flight.floquet_steps;
  fo.coefficient_samples = run.spec.flight.floquet_samples;
  fo.integrator = run.spec.flight.floquet_integrator;
  const flight::FloquetResult fl = flight::floquet_stability(*r.blade, u, r.condition.advance_ratio, r.response, fo);
  const int m = r.blade->basis().mode_count;
  for (std::size_t i = 0; i < fl.exponents.size() && i < kPrintedExponents; ++i) {
    const flight::FloquetExponent& e = fl.exponents[i];
    // followed across the sweep by its averaged mode's shape: smoother in the parameter than the
    // monodromy eigenvector at psi = 0, which the periodic terms mix
    p.eigen.push_back({e.label, e.s.real(), e.s.imag(), e.damping_ratio, fl.averaged_vectors.col(e.averaged_mode).head(m)});
  }
  p.scalars.push_back({"stable", fl.stable() ? 1.0 : 0.0});
  return p;
}

}  // namespace

study::SweepPoint trim_sweep_point(const BladeRun& run) { return flight_point(run, false); }
study::SweepPoint floquet_sweep_point(const BladeRun& run) { return flight_point(run, true); }

int run_trim(const FlightOptions& o) { return run_flight(o, false); }
int run_floquet(const FlightOptions& o) { return run_flight(o, true); }

}  // namespace rota::app
