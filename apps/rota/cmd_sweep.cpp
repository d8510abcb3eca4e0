// `rota sweep`: one analysis of the case repeated over equally spaced values of one of its
// numbers, the points in parallel, the eigenvalues followed across the values by correlation.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cmd_common.hpp"
#include "progress.hpp"
#include "sweep_analyses.hpp"
#include "rota/core/version.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/json_text.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"
#include "rota/output/sweep_output.hpp"
#include "rota/study/sweep.hpp"

namespace rota::app {
namespace {

using study::SweepBranch;
using study::SweepPoint;

// What a run is: the case as given, the parameter and the analysis.
struct Sweep {
  const SweepOptions& options;
  BladeRun nominal;  // the case file as written (validated, not resolved)
  double nominal_value = 0.0;
  std::vector<double> values;
  const SweepAnalysis& analysis;
};

std::vector<SweepPoint> solve(const Sweep& s) {
  const std::string& file = s.options.case_file;
  // Each point re-reads the whole edited case, so that everything derived from the parameter
  // (a section's stiffness, a uniform blade's tuning) follows it.
  auto edited = [&s, &file](double value) {
    BladeRun run = parse_blade_run(input::with_parameter(s.nominal.text, file, s.options.param, value), file);
    run.structure = s.analysis.structure(run.c, run.spec);
    return run;
  };
  auto progress = progress_reporter("sweep");
  const QuietLogs quiet;
  if (s.analysis.continued) {  // by continuation: a thread's points in order, each from the last
    auto point = [&](double value, study::SweepState& state) { return s.analysis.continued(edited(value), state); };
    return study::run_sweep_continued(s.values, point, s.options.threads, progress);
  }
  auto point = [&](double value) { return s.analysis.point(edited(value)); };
  return study::run_sweep(s.values, point, s.options.threads, progress);
}

input::Json document(const Sweep& s, const std::vector<SweepPoint>& points, const std::vector<SweepBranch>& branches,
                  double wall_time_s) {
  input::Json doc = {{"rota_version", kVersion},
                  {"command", "sweep"},
                  {"case", s.options.case_file},
                  {"input_sha256", sha256_hex(s.nominal.text)},
                  {"units", output::blade_units_json(s.nominal.c.units)},
                  {"wall_time_s", wall_time_s},
                  {"param", s.options.param},
                  {"param_in_case", s.nominal_value},
                  {"analysis", s.analysis.name}};
  const input::Json result = output::sweep_result_json(points, branches);  // named: items() does not keep it alive
  for (const auto& [key, value] : result.items()) doc[key] = value;
  return doc;
}

// Undamped analyses have real parts all zero: the table leaves those columns out.
bool has_real_parts(const SweepBranch& b) {
  return std::any_of(b.real_per_rev.begin(), b.real_per_rev.end(), [](double x) { return std::isfinite(x) && x != 0; });
}

// The lowest correlation by which a branch was followed from one point to the next.
struct WeakestLink {
  double mac = 1.0;
  const SweepBranch* branch = nullptr;
  std::size_t point = 0;
};

WeakestLink weakest_link(const std::vector<SweepBranch>& branches) {
  WeakestLink w;
  for (const SweepBranch& b : branches) {
    for (std::size_t k = 0; k < b.mac.size(); ++k) {
      if (std::isfinite(b.mac[k]) && b.mac[k] < w.mac) w = {b.mac[k], &b, k};
    }
  }
  return w;
}

// Below this, a branch may have jumped to another mode between two points.
constexpr double kWeakCorrelation = 0.5;

void warn_weak_correlation(const Sweep& s, const std::vector<SweepPoint>& points, const std::vector<SweepBranch>& branches) {
  const WeakestLink w = weakest_link(branches);
  if (w.branch && w.mac < kWeakCorrelation) {
    spdlog::warn("branch {} at {} = {:g} correlates with the previous point by only {:.3f}: branches may have been "
                 "exchanged there; sweep with more values",
                 w.branch->label, s.options.param, points[w.point].value, w.mac);
  }
}

std::string column(double x, std::size_t width) {
  return std::isfinite(x) ? fmt::format(" {:>{}.6g}", x, width) : fmt::format(" {:>{}}", "", width);
}

// The table's columns: the value, the scalars, per branch its imaginary and (when not all zero) real part.
struct Table {
  std::vector<std::string> scalars, names;
  std::size_t width(std::size_t i) const { return std::max<std::size_t>(11, names[i].size()); }
};

Table table_columns(const std::vector<SweepPoint>& points, const std::vector<SweepBranch>& branches) {
  Table t;
  t.scalars = study::scalar_names(points);
  t.names.push_back("value");
  t.names.insert(t.names.end(), t.scalars.begin(), t.scalars.end());
  for (const SweepBranch& b : branches) {
    if (has_real_parts(b)) t.names.push_back(b.label + "_real");
    t.names.push_back(b.label + "_imag");
  }
  return t;
}

void print_row(const Table& t, const SweepPoint& p, std::size_t k, const std::vector<SweepBranch>& branches) {
  std::size_t i = 0;
  std::cout << column(p.value, t.width(i++));
  if (!p.ok) {
    std::cout << "  failed (see stderr)\n";
    return;
  }
  for (const std::string& n : t.scalars) std::cout << column(study::scalar(p, n), t.width(i++));
  for (const SweepBranch& b : branches) {
    if (has_real_parts(b)) std::cout << column(b.real_per_rev[k], t.width(i++));
    std::cout << column(b.imag_per_rev[k], t.width(i++));
  }
  std::cout << "\n";
}

void print_table(const Sweep& s, const std::vector<SweepPoint>& points, const std::vector<SweepBranch>& branches) {
  const std::string over = s.values.size() == 1 ? fmt::format("at {:g}", s.values.front())
                                                 : fmt::format("over {} values from {:g} to {:g}", s.values.size(),
                                                               s.values.front(), s.values.back());
  std::cout << fmt::format("Sweep of {} ({:g} in the case) {}: {} ({}) of {}\n", s.options.param, s.nominal_value,
                           over, s.analysis.name, s.analysis.what, s.options.case_file);
  if (!branches.empty()) {
    std::cout << "Eigenvalues s / Omega per rev (Hz where the rotor does not turn), followed by eigenvector "
                 "correlation (MAC); real parts that are all zero are left out.\n";
  }
  const Table t = table_columns(points, branches);
  std::cout << "\n";
  for (std::size_t i = 0; i < t.names.size(); ++i) std::cout << fmt::format(" {:>{}}", t.names[i], t.width(i));
  std::cout << "\n";
  for (std::size_t k = 0; k < points.size(); ++k) print_row(t, points[k], k, branches);
  if (!branches.empty()) {
    std::cout << fmt::format("\nLowest correlation between neighbouring points (MAC): {:.3f}\n", weakest_link(branches).mac);
  }
}

void write_files(const Sweep& s, const std::vector<SweepPoint>& points, const std::vector<SweepBranch>& branches,
                 const input::Json& doc, const std::filesystem::path& dir) {
  output::write_sweep_csv(dir, points, branches);
  output::write_file_atomic(dir / "result.json", input::json_text(doc) + "\n");
  if (s.options.plots) output::draw_sweep_plots(dir);  // it reads result.json
}

// Says on stderr which points failed and why; the number of them.
int report_failures(const Sweep& s, const std::vector<SweepPoint>& points) {
  int failed = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k].ok) continue;
    ++failed;
    spdlog::error("point {} of {}, {} = {:g}, failed: {}", k + 1, points.size(), s.options.param, points[k].value,
                  points[k].error);
  }
  if (failed > 0) spdlog::error("{} of {} points failed", failed, points.size());
  return failed;
}

}  // namespace

int run_sweep(const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const BladeRun nominal = read_blade_run(o.case_file);
  const double nominal_value = input::parameter_value(nominal.text, o.case_file, o.param);  // a bad path: exit 2
  const SweepAnalysis& chosen = o.analysis.empty() ? default_sweep_analysis(nominal.c) : sweep_analysis(o.analysis);
  const Sweep s{o, nominal, nominal_value, parse_sweep_values(o.values), chosen};
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);  // checked before any point is solved
  spdlog::info("sweep of {} over {} values from {:g} to {:g}: {} analysis", o.param, s.values.size(), s.values.front(),
               s.values.back(), chosen.name);

  const std::vector<SweepPoint> points = solve(s);
  const std::vector<SweepBranch> branches = study::track_modes(points, chosen.follow_labels);
  warn_weak_correlation(s, points, branches);
  const input::Json doc = document(s, points, branches, seconds_since(t0));
  output::require_finite(doc);
  if (!o.json) print_table(s, points, branches);
  if (out) write_files(s, points, branches, doc, out->path());
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);  // failed points are results too: the set is whole
  return report_failures(s, points) > 0 ? int(ExitCode::not_converged) : 0;
}

}  // namespace rota::app
