// `rota hover`: the coupled aeroelastic equilibrium of the blade in hover and its stability.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>
#include <iostream>

#include "rota/beam/blade_model.hpp"
#include "cmd_common.hpp"
#include "progress.hpp"
#include "sweep_analyses.hpp"
#include "rota/hover/hover_analysis.hpp"
#include "rota/input/json_text.hpp"
#include "rota/input/schema.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/hover_output.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"

namespace rota::app {
namespace {

constexpr std::size_t kPrintedEigenvalues = 12;
constexpr std::size_t kSweptEigenvalues = 12;  // the lowest, followed across a sweep

void print_hover(const BladeRun& run, const hover::HoverAnalysis& h) {
  print_blade_header("Hover", run);
  const hover::HoverResult& e = h.equilibrium;
  const output::UnitLabels u = output::unit_labels(run.c.units);
  std::cout << fmt::format("Rotor: solidity {:.4f}, Lock number {:.3f}, c/R {:.4f}\n", e.rotor.solidity,
                           e.rotor.lock_number, e.rotor.chord_over_radius);
  std::cout << fmt::format("Trim: collective {:.4f} deg, C_T {:.5e}, C_T/sigma {:.5f}, C_Q {:.5e}, inflow {:.5f}\n",
                           e.collective_deg, e.thrust_coefficient, e.ct_over_sigma, e.torque_coefficient, e.inflow);
  const beam::NodeDeflection& t = e.equilibrium.tip;
  std::cout << fmt::format("Tip: u1 = {:.5g} {}, u2 = {:.5g} {}, u3 = {:.5g} {}, twist = {:.5g} rad "
                           "({} Newton iterations, {} coupled)\n\n",
                           t.u1, u.length, t.u2, u.length, t.u3, u.length, t.twist, e.equilibrium.iterations,
                           e.coupled_iterations);
  const auto& ev = h.stability.eigenvalues;
  std::cout << fmt::format("Stability ({} system, {} {}): eigenvalues per rev, least frequency first\n",
                           h.stability.method, h.stability.basis, h.stability.method == "full" ? "dofs" : "modes");
  if (h.stability.solver == "arnoldi")
    std::cout << fmt::format("(shift-invert Arnoldi: every eigenvalue with |s| below {:.4g} per rev)\n",
                             h.stability.complete_below);
  if (!h.stability.fallback.empty())
    std::cout << fmt::format("(every eigenvalue by the dense solve: {})\n", h.stability.fallback);
  std::cout << fmt::format("{:>5} {:>6} {:>12} {:>12} {:>10} {:>8} {:>8} {:>8} {:>8}\n", "index", "label", "real",
                           "imag", "zeta", "flap", "lag", "torsion", "axial");
  for (std::size_t i = 0; i < ev.size() && i < kPrintedEigenvalues; ++i) {
    const structure::Participation& p = ev[i].participation;
    std::cout << fmt::format("{:>5} {:>6} {:>12.5f} {:>12.5f} {:>10.5f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f}{}\n", i + 1,
                             ev[i].label, ev[i].s.real(), ev[i].s.imag(), ev[i].damping_ratio, p.flap, p.lag,
                             p.torsion, p.axial,
                             ev[i].unstable() ? "  UNSTABLE" : "");
  }
  if (ev.size() > kPrintedEigenvalues)
    std::cout << fmt::format("({} more in result.json / eigenvalues.csv)\n", ev.size() - kPrintedEigenvalues);
  std::cout << (h.stability.stable() ? "\nThe blade is stable.\n" : "\nThe blade is UNSTABLE (a real part > 0).\n");
}

// One hover analysis of the run. An input error that shows only once the blade is built (more
// axial modes asked for the modal basis than the blade has) comes without a place: it is put at
// the case's `stability` key that asked for them.
hover::HoverAnalysis located_hover_analysis(const BladeRun& run, const hover::HoverOptions& o,
                                               const hover::StabilityOptions& so) {
  try {
    return hover::hover_analysis(run.structure, o, so);
  } catch (const InputError& e) {
    if (!e.where().file.empty()) throw;
    const YAML::Node stability = run.c.root["stability"];
    const YAML::Node key = stability.IsMap() ? stability["axial_modes"] : YAML::Node();
    throw InputError(key.IsDefined() ? input::location(key, run.c.file) : SourceLocation{run.c.file}, e.message());
  }
}

}  // namespace

study::SweepPoint hover_sweep_point(const BladeRun& run) {
  study::SweepState none;
  return hover_sweep_point_continued(run, none);
}

// By continuation: the equilibrium started from the previous point's (HoverStart in `state`).
study::SweepPoint hover_sweep_point_continued(const BladeRun& run, study::SweepState& state) {
  hover::HoverOptions o = run.spec.aero.hover;
  if (const auto* start = std::any_cast<hover::HoverStart>(&state)) o.start = *start;
  // the lowest kSweptEigenvalues followed across the sweep: an Arnoldi solve returns at least them
  hover::StabilityOptions so = run.spec.aero.stability;
  so.eigenvalues = std::max(so.eigenvalues, int(kSweptEigenvalues));
  const hover::HoverAnalysis h = located_hover_analysis(run, o, so);
  state = hover::HoverStart{h.equilibrium.equilibrium.q, h.equilibrium.inflow, h.equilibrium.collective_deg};
  const hover::HoverResult& e = h.equilibrium;
  const beam::NodeDeflection& t = e.equilibrium.tip;
  study::SweepPoint p;
  p.scalars = {{"collective_deg", e.collective_deg}, {"ct_over_sigma", e.ct_over_sigma}, {"inflow", e.inflow},
               {"tip_u1", t.u1},  {"tip_u2", t.u2}, {"tip_u3", t.u3}, {"tip_twist", t.twist},
               {"stable", h.stability.stable() ? 1.0 : 0.0}};
  const auto& ev = h.stability.eigenvalues;
  for (std::size_t i = 0; i < ev.size() && i < kSweptEigenvalues; ++i)
    p.eigen.push_back({ev[i].label, ev[i].s.real(), ev[i].s.imag(), ev[i].damping_ratio, ev[i].shape});
  return p;
}

int run_hover(const BladeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);  // checked before anything is computed
  run.structure = input::aeroelastic_case(run.c, run.spec);

  spdlog::info("hover: aeroelastic equilibrium and {} stability", run.spec.aero.stability.method ==
                                                                        hover::StabilityMethod::full ? "full" : "modal");
  const int dofs = beam::BladeModel(run.structure).dofs();
  note_model_size(dofs);
  hover::HoverOptions ho = run.spec.aero.hover;
  ho.progress = run_lines(dofs);
  const hover::HoverAnalysis h = located_hover_analysis(run, ho, run.spec.aero.stability);

  if (h.equilibrium.max_angle_of_attack_deg > aero::kStallWarningDeg)
    spdlog::warn("the angle of attack reaches {:.1f} deg along the span: the linear lift has no stall, so "
                 "lift and damping there are overestimated", h.equilibrium.max_angle_of_attack_deg);
  const input::Json doc = result_document("hover", run, seconds_since(t0), output::hover_result_json(h));
  output::require_finite(doc);
  if (!o.json) print_hover(run, h);
  if (out) {
    output::write_hover_csvs(out->path(), h);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_blade_plots(out->path(), "hover");
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

}  // namespace rota::app
