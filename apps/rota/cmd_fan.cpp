// `rota fan`: the fan (Campbell) diagram, rotating frequencies against rotor speed.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <iostream>

#include "cmd_common.hpp"
#include "rota/input/json_text.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"
#include "rota/structure/fan_diagram.hpp"

namespace rota::app {
namespace {

// Default speeds: 0 to 1.2 times the case's rpm in 25 steps.
constexpr double kDefaultTopSpeed = 1.2;
constexpr int kDefaultSteps = 25;

std::vector<double> speeds(const BladeOptions& o, const BladeRun& run) {
  if (!o.rpm.empty()) return parse_rpm_range(o.rpm);  // checked by the command line already
  const double rpm = run.spec.rotor.rpm;
  if (!(rpm > 0)) {
    const YAML::Node& root = run.c.root;  // const: reading never inserts keys
    throw InputError(input::location(root["rotor"]["rpm"], run.c.file),
                     "rotor.rpm: is 0, so there is no default range of speeds; give them with "
                     "`rota fan --rpm START:STOP:STEP`");
  }
  std::vector<double> out;
  for (int k = 0; k <= kDefaultSteps; ++k) out.push_back(kDefaultTopSpeed * rpm * k / kDefaultSteps);
  return out;
}

// A bar redrawn in place on a terminal; otherwise one log line per speed.
std::function<void(int, int)> progress_reporter(const std::vector<double>& rpm) {
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  return [tty, rpm](int done, int total) {
    if (tty) {
      constexpr int width = 30;
      const int filled = total > 0 ? width * done / total : width;
      std::fprintf(stderr, "\rspeed %d/%d [%s%s]", done, total, std::string(std::size_t(filled), '#').c_str(),
                   std::string(std::size_t(width - filled), ' ').c_str());
      if (done >= total) std::fputc('\n', stderr);
      std::fflush(stderr);
    } else {
      const double speed = done >= 1 && std::size_t(done) <= rpm.size() ? rpm[std::size_t(done - 1)] : 0.0;
      spdlog::info("speed {}/{} ({:g} rpm)", done, total, speed);
    }
  };
}

void print_fan(const BladeRun& run, const structure::FanResult& r) {
  print_blade_header("Fan diagram", run);
  std::cout << fmt::format("{} speeds from {:g} to {:g} rpm, {} branches followed by mode shape "
                           "correlation (MAC); frequencies in Hz.\n\n",
                           r.rpm.size(), r.rpm.empty() ? 0.0 : r.rpm.front(),
                           r.rpm.empty() ? 0.0 : r.rpm.back(), r.branches.size());
  std::cout << fmt::format("{:>9}", "rpm");
  for (const auto& b : r.branches) std::cout << fmt::format(" {:>10}", b.label);
  std::cout << "\n";
  for (std::size_t k = 0; k < r.rpm.size(); ++k) {
    std::cout << fmt::format("{:>9.6g}", r.rpm[k]);
    for (const auto& b : r.branches) {
      std::cout << (k < b.frequency_hz.size() ? fmt::format(" {:>10.5g}", b.frequency_hz[k]) : fmt::format(" {:>10}", ""));
    }
    std::cout << "\n";
  }
  double worst = 1.0;
  for (const auto& b : r.branches) {
    for (double m : b.mac) worst = std::min(worst, m);
  }
  std::cout << fmt::format("\nLowest correlation between neighbouring speeds (MAC): {:.3f}\n", worst);
  for (const auto& b : r.branches) {
    const int k = b.changed_from();
    if (k >= 0)
      std::cout << fmt::format("Branch {} is the {} mode from {:g} rpm on (the modes exchange character there: a "
                               "veering, the frequencies do not cross)\n",
                               b.label, b.mode_label.back(), r.rpm[std::size_t(k)]);
  }
}

}  // namespace

int run_fan(const BladeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  const std::vector<double> rpm = speeds(o, run);  // before the (longer) resolution of the blade
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);
  resolve(run);

  const int count = o.count ? *o.count : run.spec.modes.count;
  spdlog::info("fan diagram: {} modes at {} speeds", count, rpm.size());
  const structure::FanResult r = structure::fan_diagram(run.structure, rpm, count, progress_reporter(rpm));

  const input::Json doc = result_document("fan", run, seconds_since(t0), output::fan_result_json(r));
  output::require_finite(doc);
  if (!o.json) print_fan(run, r);
  if (out) {
    output::write_fan_csv(out->path(), r);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_blade_plots(out->path(), "fan");
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

}  // namespace rota::app
