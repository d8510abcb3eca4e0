// rota_study: the parametric free-vibration studies of the two composite hingeless blades
// (NASA CR-4665, cases H1 and H2; docs/studies.md). For each blade file
//   examples/composite_blade_single_cell.yaml, examples/composite_blade_two_cell.yaml
// it reads the materials and the box section (input::load_case) and the rotor/blade numbers
// (input::structural_case), builds the uniform blade in C++ through the section solver, and
// writes into the output directory (default examples/studies/), per blade:
//   <blade>_lambda_h.csv/.png   frequencies (per rev) vs the horizontal-wall ply angle, vertical at 0
//   <blade>_lambda_v.csv/.png   vs the vertical-wall ply angle (web included), horizontal at 0
//   <blade>_sweep.csv/.png      vs the tip sweep, 0..40 deg, baseline plies
//   <blade>_anhedral.csv/.png   vs the tip anhedral, -20..20 deg, baseline plies
// Each mode is followed by MAC from the baseline (0) and named there. PNGs are drawn by
// tools/plot_study.py with /usr/bin/python3 (matplotlib). Exit codes as `rota`: 0 success,
// 2 bad input or usage, 3 a solver did not converge, 1 anything else.
#include <spawn.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/numerics/blas_threads.hpp"
#include "rota/study/composite_study.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace rota;

namespace {

struct BladeFile {
  std::string name;  // output prefix
  std::string file;  // under the examples directory
};
const std::vector<BladeFile> kBlades = {{"single_cell", "composite_blade_single_cell.yaml"},
                                        {"two_cell", "composite_blade_two_cell.yaml"}};

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0; from + i * step <= to + 1e-9 * std::abs(step); ++i) v.push_back(from + i * step);
  return v;
}

// The box section the blade's first station names (or the case's only section).
const section::SectionSpec& blade_section(const input::Case& c) {
  std::string name;
  const YAML::Node st = c.root["blade"]["stations"];
  if (st.IsSequence() && st.size() > 0 && st[0]["section"]) name = st[0]["section"].as<std::string>();
  const section::SectionSpec* s = name.empty() ? (c.sections.size() == 1 ? &c.sections[0] : nullptr)
                                               : c.find_section(name);
  if (!s) throw InputError({c.file, 0, 0}, "no section named by blade.stations[1].section");
  if (!std::holds_alternative<section::BoxSpec>(s->geometry))
    throw InputError(s->where, "section " + s->name + " is not a box: the ply-angle studies need a box");
  return *s;
}

bool plot(const std::vector<std::string>& csvs) {
  const std::string python = "/usr/bin/python3";
  const char* env = std::getenv("ROTA_TOOLS_DIR");
  const fs::path script = fs::path(env && *env ? env : ROTA_SOURCE_DIR "/tools") / "plot_study.py";
  std::error_code ec;
  if (!fs::exists(python, ec) || !fs::exists(script, ec)) {
    spdlog::warn("plots skipped: {} or {} not found", python, script.string());
    return false;
  }
  std::vector<std::string> args = {python, script.string()};
  args.insert(args.end(), csvs.begin(), csvs.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    spdlog::warn("plots failed (plot_study.py); the CSV tables are written");
    return false;
  }
  return true;
}

void summary(const std::string& blade, const study::ParametricStudy& s) {
  std::cout << fmt::format("{} {} ({} values, min MAC {:.3f})\n", blade, s.parameter, s.values.size(), s.min_mac());
  for (const auto& b : s.branches) {
    double lo = INFINITY, hi = -INFINITY;
    int ilo = 0, ihi = 0;
    for (std::size_t k = 0; k < b.per_rev.size(); ++k) {
      if (b.per_rev[k] < lo) lo = b.per_rev[k], ilo = int(k);
      if (b.per_rev[k] > hi) hi = b.per_rev[k], ihi = int(k);
    }
    std::cout << fmt::format("  {:>3}: ref {:.4f}/rev  min {:.4f} at {:g}  max {:.4f} at {:g}  range {:.4f}\n",
                             b.label, b.per_rev[s.reference_index], lo, s.values[ilo], hi, s.values[ihi],
                             hi - lo);
  }
}

int run(int argc, char** argv) {
  CLI::App app{"rota_study: free-vibration parametric studies of the composite blades (docs/studies.md)"};
  std::string examples = ROTA_SOURCE_DIR "/examples", out_dir, only;
  bool no_plots = false;
  double ply_step = 15.0;
  int modes = 6, threads = 0;
  app.add_option("--examples", examples, "directory of the blade case files")->capture_default_str();
  app.add_option("-o,--output", out_dir, "output directory (default: EXAMPLES/studies)");
  app.add_option("--blade", only, "only this blade: single_cell or two_cell")
      ->check(CLI::IsMember({"single_cell", "two_cell"}));
  app.add_option("--ply-step", ply_step, "ply-angle step [deg], from -90 to 90")->capture_default_str()
      ->check(CLI::Range(1.0, 90.0));
  app.add_option("--modes", modes, "modes followed")->capture_default_str()->check(CLI::Range(1, 20));
  app.add_option("--threads", threads, "blades solved at once (0: the hardware concurrency)")
      ->capture_default_str()->check(CLI::Range(0, 256));
  app.add_flag("--no-plots", no_plots, "write the CSV tables only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : int(ExitCode::bad_input);
  }
  if (out_dir.empty()) out_dir = (fs::path(examples) / "studies").string();
  fs::create_directories(out_dir);

  const std::vector<double> plies = range(-90.0, 90.0, ply_step), sweeps = range(0.0, 40.0, 5.0),
                            anhedrals = range(-20.0, 20.0, 5.0);
  std::vector<std::string> csvs;
  for (const BladeFile& bf : kBlades) {
    if (!only.empty() && only != bf.name) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const input::Case c = input::load_case((fs::path(examples) / bf.file).string());
    const section::SectionSpec base = blade_section(c);
    const study::BladeLayout layout = study::blade_layout(input::structural_case(c));
    const beam::BeamSection baseline = study::analyse_section(base, c.materials);
    std::cout << fmt::format(
        "{}: R = {:g}, {:g} rpm, e = {:g}, tip {:g} ({} el.), {} straight elements; section {}: m = {:.4g}, "
        "EA = {:.4g}, GJ = {:.4g}, EI_flap = {:.4g}, EI_lag = {:.4g}\n",
        bf.name, layout.rotor.radius, layout.rotor.rpm, layout.rotor.root_offset, layout.tip.length,
        layout.tip.elements, layout.elements, base.name, baseline.mass, baseline.stiffness(0, 0),
        baseline.stiffness(3, 3), baseline.stiffness(4, 4), baseline.stiffness(5, 5));

    auto ply_builder = [&](bool horizontal) {
      return [&, horizontal](double angle) {
        section::SectionSpec spec = base;
        const auto& box = std::get<section::BoxSpec>(base.geometry);
        spec.geometry = horizontal ? study::with_wall_angles(box, angle, 0.0)
                                   : study::with_wall_angles(box, 0.0, angle);
        return study::uniform_blade_case(layout, study::analyse_section(spec, c.materials), base.name);
      };
    };
    auto tip_builder = [&](bool sweep) {
      return [&, sweep](double angle) {
        study::BladeLayout l = layout;
        (sweep ? l.tip.sweep_deg : l.tip.anhedral_deg) = angle;
        return study::uniform_blade_case(l, baseline, base.name);
      };
    };
    study::StudyOptions o;
    o.modes = modes;
    o.threads = threads;
    struct Job {
      const char* suffix;
      const char* parameter;
      const std::vector<double>* values;
      study::CaseBuilder build;
    };
    const std::vector<Job> jobs = {{"lambda_h", "lambda_h_deg", &plies, ply_builder(true)},
                                   {"lambda_v", "lambda_v_deg", &plies, ply_builder(false)},
                                   {"sweep", "sweep_deg", &sweeps, tip_builder(true)},
                                   {"anhedral", "anhedral_deg", &anhedrals, tip_builder(false)}};
    for (const Job& j : jobs) {
      const study::ParametricStudy s = study::run_parametric_study(j.parameter, *j.values, j.build, o);
      const std::string path = (fs::path(out_dir) / (bf.name + "_" + j.suffix + ".csv")).string();
      std::ofstream out(path);
      if (!out) throw std::runtime_error("cannot write " + path);
      write_study_csv(s, out);
      if (!out.flush()) throw std::runtime_error("cannot write " + path);
      csvs.push_back(path);
      summary(bf.name, s);
      if (s.min_mac() < 0.5)
        spdlog::warn("{} {}: a branch was followed with MAC {:.2f} (< 0.5); check the table", bf.name,
                     j.parameter, s.min_mac());
    }
    std::cout << fmt::format("{}: {:.1f} s\n", bf.name,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  if (!no_plots && !csvs.empty()) plot(csvs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  rota::numerics::single_threaded_blas();  // ROTA parallelizes over points itself (numerics/blas_threads.hpp)
  auto logger = spdlog::stderr_logger_mt("rota_study");
  logger->set_pattern("%l: %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::warn);
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return int(ExitCode::bad_input);
  } catch (const ConvergenceError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return int(ExitCode::not_converged);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return int(ExitCode::other);
  }
}
