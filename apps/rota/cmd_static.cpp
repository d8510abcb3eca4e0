// `rota static`: the nonlinear static equilibrium of the rotating blade.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <optional>
#include <iostream>

#include "cmd_common.hpp"
#include "progress.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/input/json_text.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::app {
namespace {

void print_static(const BladeRun& run, const structure::StaticResult& r) {
  print_blade_header("Static equilibrium", run);
  const output::UnitLabels u = output::unit_labels(run.c.units);
  std::cout << fmt::format("{:>5} {:>4} {:>11} {:>11} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "node",
                           "part", "r", "s", "u1", "u2", "u3", "twist", "slope_flap", "slope_lag");
  for (std::size_t i = 0; i < r.stations.size(); ++i) {
    const beam::NodeDeflection& d = r.stations[i];
    std::cout << fmt::format("{:>5} {:>4} {:>11.5g} {:>11.5g} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}\n",
                             i + 1, d.tip_part ? "tip" : "", d.r, d.s, d.u1, d.u2, d.u3, d.twist,
                             d.slope_flap, d.slope_lag);
  }
  const beam::NodeDeflection& t = r.tip;
  std::cout << fmt::format("\ntip: u1 = {:.6g} {}, u2 = {:.6g} {}, u3 = {:.6g} {}, twist = {:.6g} rad, "
                           "slope_flap = {:.6g}, slope_lag = {:.6g}\n",
                           t.u1, u.length, t.u2, u.length, t.u3, u.length, t.twist, t.slope_flap, t.slope_lag);
  std::cout << fmt::format("Newton: {} iterations in {} load step{}, residual {:.3e} {}{}\n", r.iterations,
                           r.load_steps, r.load_steps == 1 ? "" : "s", r.residual_norm, u.force,
                           r.convergence.accepted_by == numerics::Convergence::AcceptedBy::floor
                               ? " (at the round-off floor, above the tolerance)"
                               : "");
}

}  // namespace

int run_static(const BladeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);  // checked before anything is computed
  resolve(run);

  const beam::BladeModel model(run.structure);
  spdlog::info("static equilibrium: {} degrees of freedom", model.dofs());
  note_model_size(model.dofs());
  structure::StaticOptions so;
  so.progress = run_lines(model.dofs());
  const structure::StaticResult r = structure::solve_static(model, so);  // ConvergenceError: exit 3

  const input::Json doc = result_document("static", run, seconds_since(t0), output::static_result_json(r));
  output::require_finite(doc);
  if (!o.json) print_static(run, r);
  if (out) {
    output::write_static_csvs(out->path(), r);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_blade_plots(out->path(), "static");
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

}  // namespace rota::app
