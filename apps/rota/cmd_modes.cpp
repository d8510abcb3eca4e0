// `rota modes`: the free vibration of the rotating blade about its static equilibrium.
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
#include "rota/structure/free_vibration.hpp"

namespace rota::app {
namespace {

void print_modes(const BladeRun& run, const structure::ModesResult& r) {
  print_blade_header("Free vibration", run);
  const output::UnitLabels u = output::unit_labels(run.c.units);
  const beam::NodeDeflection& t = r.equilibrium.tip;
  std::cout << fmt::format("About the static equilibrium: tip u1 = {:.4g} {}, u2 = {:.4g} {}, u3 = {:.4g} {}, "
                           "twist = {:.4g} rad ({} Newton iterations)\n\n",
                           t.u1, u.length, t.u2, u.length, t.u3, u.length, t.twist, r.equilibrium.iterations);
  std::cout << fmt::format("{:>5} {:>6} {:>14} {:>10} {:>8} {:>8} {:>8} {:>8}\n", "mode", "label",
                           "frequency_hz", "per_rev", "flap", "lag", "torsion", "axial");
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const structure::Mode& m = r.modes[i];
    const structure::Participation& p = m.participation;
    std::cout << fmt::format("{:>5} {:>6} {:>14.6g} {:>10.4f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f}\n", i + 1,
                             m.label, m.frequency_hz, m.frequency_per_rev, p.flap, p.lag, p.torsion, p.axial);
  }
  std::cout << "\nParticipation: shares of the kinetic energy of each mode.\n";
}

}  // namespace

int run_modes(const BladeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);  // checked before anything is computed
  resolve(run);
  note_model_size(beam::BladeModel(run.structure).dofs());

  structure::ModesOptions options = run.spec.modes;
  if (o.count) options.count = *o.count;
  const beam::BladeModel model(run.structure);
  spdlog::info("free vibration: {} modes of {} degrees of freedom", options.count, model.dofs());
  const structure::ModesResult r = structure::solve_modes(model, options);

  const input::Json doc = result_document("modes", run, seconds_since(t0), output::modes_result_json(r));
  output::require_finite(doc);
  if (!o.json) print_modes(run, r);
  if (out) {
    output::write_modes_csvs(out->path(), r);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_blade_plots(out->path(), "modes");
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

}  // namespace rota::app
