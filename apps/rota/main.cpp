// The `rota` program: subcommands over the ROTA library. Exit codes (docs/user-guide.md):
// 0 success, 2 bad input or usage, 3 a solver did not converge, 130 `optimize` interrupted (its
// checkpoint written), 1 anything else (an output not written, stdout included).
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "checked_stdout.hpp"
#include "cmd_common.hpp"
#include "sweep_analyses.hpp"
#include "rota/core/error.hpp"
#include "rota/core/resource_error.hpp"
#include "rota/core/version.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/reference.hpp"
#include "rota/numerics/blas_threads.hpp"

namespace {

int code(rota::ExitCode c) { return static_cast<int>(c); }

// A CLI11 check from a reference setter, so that a bad --about or --axes is a usage error.
CLI::Validator reference_check(void (*set)(rota::input::Reference&, const std::string&), const char* name) {
  return CLI::Validator(
      [set](std::string& text) {
        rota::input::Reference ref;
        try {
          set(ref, text);
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
        return std::string();
      },
      name);
}

// "section, static, ...": the subcommands of the program, in the order of --help.
std::string command_list(CLI::App& app) {
  std::string names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + c->get_name();
  return names;
}

bool has_command(CLI::App& app, const std::string& name) {
  return !app.get_subcommands([&name](const CLI::App* c) { return c->get_name() == name; }).empty();
}

// CLI11's message in the program's words where it speaks of subcommands.
std::string usage_error_text(const CLI::ParseError& e, const std::string& commands) {
  if (e.get_name() == "RequiredError" && std::string(e.what()).find("subcommand") != std::string::npos)
    return "a command is required; the commands are: " + commands;
  return e.what();
}

int run(int argc, char** argv) {
  CLI::App app{"ROTA: composite helicopter rotor blade analysis"};
  app.set_version_flag("--version", std::string("rota ") + rota::kVersion);
  app.require_subcommand(1);

  app.add_subcommand("schema", "print the case-file reference (Markdown)");

  std::string check_file;
  CLI::App* check = app.add_subcommand("check", "validate a case file and print it fully resolved");
  check->add_option("CASE", check_file, "case file (YAML)")->required();

  rota::app::SectionOptions so;
  int order = 0;
  CLI::App* sec = app.add_subcommand("section", "cross-section analysis: stiffness, centres, mass");
  sec->add_option("CASE", so.case_file, "case file (YAML)")->required();
  sec->add_option("--section", so.section, "analyze only this section");
  sec->add_flag("--json", so.json, "print the result as one JSON document on stdout");
  sec->add_option("-o,--output", so.out_dir, "write result.json, CSV tables and plots into this directory");
  bool no_plots = false;
  sec->add_flag("--no-plots", no_plots, "with -o: do not draw the PNG plots");
  CLI::Option* order_opt = sec->add_option("--order", order, "element order of generated meshes (1 or 2)")
                               ->check(CLI::IsMember({1, 2}));
  sec->add_option("--about", so.about,
                  "report the matrices about this point: origin, shear_center, tension_center, "
                  "mass_center or X2,X3 (overrides the case file)")
      ->check(reference_check(rota::input::set_point, "POINT"));
  sec->add_option("--axes", so.axes,
                  "report the matrices in these axes: section, principal or an angle in degrees "
                  "from x2 toward x3 (overrides the case file)")
      ->check(reference_check(rota::input::set_axes, "AXES"));

  // The blade analyses share their options.
  rota::app::BladeOptions bo;
  bool blade_no_plots = false;
  int count = 0;
  auto blade_command = [&](const char* name, const char* what) {
    CLI::App* cmd = app.add_subcommand(name, what);
    cmd->add_option("CASE", bo.case_file, "case file (YAML) with a rotor and a blade")->required();
    cmd->add_flag("--json", bo.json, "print the result as one JSON document on stdout");
    cmd->add_option("-o,--output", bo.out_dir, "write result.json, CSV tables and plots into this directory");
    cmd->add_flag("--no-plots", blade_no_plots, "with -o: do not draw the PNG plots");
    return cmd;
  };
  blade_command("static", "static equilibrium of the rotating blade: deflections, twist");
  CLI::App* modes = blade_command("modes", "free vibration of the rotating blade: frequencies, mode shapes");
  CLI::App* fan = blade_command("fan", "fan diagram: rotating frequencies against rotor speed");
  blade_command("hover", "hover: aeroelastic equilibrium (trim, inflow, deflections) and stability eigenvalues");
  CLI::Option* modes_count = modes->add_option("--count", count, "number of modes (overrides modes.count)")
                                 ->check(CLI::Range(1, rota::input::kMaxModes));
  CLI::Option* fan_count = fan->add_option("--count", count, "number of modes (overrides modes.count)")
                               ->check(CLI::Range(1, rota::input::kMaxModes));
  fan->add_option("--rpm", bo.rpm,
                  "speeds START:STOP:STEP in rpm (default: 0 to 1.2 times the case's rpm in 25 steps)")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              rota::app::parse_rpm_range(text);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::string();
          },
          ""))
      ->type_name("START:STOP:STEP");

  rota::app::FlightOptions fl;
  bool flight_no_plots = false;
  auto flight_command = [&](const char* name, const char* what) {
    CLI::App* cmd = app.add_subcommand(name, what);
    cmd->add_option("CASE", fl.case_file, "case file (YAML) with a rotor, a blade, `aero` and `flight`")->required();
    cmd->add_flag("--json", fl.json, "print the result as one JSON document on stdout");
    cmd->add_option("-o,--output", fl.out_dir, "write result.json, CSV tables and plots into this directory");
    cmd->add_flag("--no-plots", flight_no_plots, "with -o: do not draw the PNG plots");
    cmd->add_option("--method", fl.method,
                    "periodic response: harmonic-balance (with the trim), or time-marching (at the trimmed controls)")
        ->check(CLI::IsMember({"harmonic-balance", "time-marching"}));
    cmd->add_option("--periodic-solver", fl.periodic_solver,
                    "time-marching: shooting (default; Newton on the state at psi = 0, a few revolutions) or march "
                    "(revolution after revolution until one repeats the last)")
        ->check(CLI::IsMember({"shooting", "march"}));
    cmd->add_option("--threads", fl.threads, "threads for the azimuths of each balance evaluation (default 1)")
        ->check(CLI::Range(1, 256));
    return cmd;
  };
  CLI::App* trim = flight_command("trim", "forward flight: coupled trim, periodic response, vibratory hub loads");
  trim->add_option("--sensitivity", fl.sensitivities,
                   "differentiate the trim, C_T, N_b/rev hub loads and objective by this case number (a path as "
                   "for sweep --param, or a tied list P1,-P2,...); repeatable")
      ->type_name("PATH")
      ->allow_extra_args(false);  // one path per --sensitivity, so that CASE may follow
  trim->add_option("--sensitivity-method", fl.sensitivity_method,
                   "direct (default; implicit function, the modal basis rebuilt as each design's), direct-fixed-basis "
                   "(the baseline's basis kept), fixed-basis-fd or rebuilt-basis-fd (central differences of re-solves, "
                   "for checking)")
      ->check(CLI::IsMember({"direct", "direct-fixed-basis", "fixed-basis-fd", "rebuilt-basis-fd"}));
  flight_command("floquet", "forward flight: trim and response as `trim`, then Floquet stability");

  rota::app::SweepOptions sw;
  bool sweep_no_plots = false;
  CLI::App* sweep = app.add_subcommand("sweep", "one analysis over values of a case parameter, modes followed by MAC");
  sweep->add_option("CASE", sw.case_file, "case file (YAML) with a rotor and a blade")->required();
  sweep->add_option("--param", sw.param, "the number to vary, a path in the case file: rotor.rpm, blade.stations.0.r, ...; several "
                    "numbers tied: comma-separated paths, '-' for the opposite sign, '*' for every list item "
                    "(sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle)")
      ->required();
  sweep->add_option("--values", sw.values, "N equally spaced values from A to B (N = 1: A alone)")
      ->required()
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              rota::app::parse_sweep_values(text);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::string();
          },
          ""))
      ->type_name("A:B:N");
  sweep->add_option("--analysis", sw.analysis, "the analysis at each value (default: hover for a case with `hover`, else modes)")
      ->check(CLI::IsMember(rota::app::sweep_analysis_names()));
  sweep->add_flag("--json", sw.json, "print the result as one JSON document on stdout");
  sweep->add_option("-o,--output", sw.out_dir, "write result.json, sweep.csv and plots into this directory");
  sweep->add_flag("--no-plots", sweep_no_plots, "with -o: do not draw the PNG plots");
  sweep->add_option("--threads", sw.threads, "points solved at once (default: the number of cores)")
      ->check(CLI::Range(1, 256));

  rota::app::OptimizeOptions op;
  bool optimize_no_plots = false;
  CLI::App* optimize = app.add_subcommand(
      "optimize", "structural optimization: the design of lowest vibratory hub loads under frequency and stability constraints");
  optimize->add_option("CASE", op.case_file, "case file (YAML) with a blade, `aero`, `flight` and `optimization`")->required();
  optimize->add_flag("--json", op.json, "print the result as one JSON document on stdout");
  optimize->add_option("-o,--output", op.out_dir,
                       "write result.json, history.csv, checkpoint.json (after every iteration) and plots here");
  optimize->add_flag("--no-plots", optimize_no_plots, "with -o: do not draw the PNG plots");
  optimize->add_option("--threads", op.threads, "threads for the design variables' pieces of each gradient (default 1)")
      ->check(CLI::Range(1, 256));
  optimize->add_option("--resume", op.resume_dir, "continue the run whose checkpoint.json is in DIR (and write there "
                                                  "unless -o is given)")
      ->type_name("DIR");

  const std::string commands = command_list(app);
  if (argc >= 2 && argv[1][0] != '-' && !has_command(app, argv[1])) {
    std::cerr << "error: unknown command \"" << argv[1] << "\"; the commands are: " << commands
              << " (rota --help says what each does)\n";
    return code(rota::ExitCode::bad_input);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "error: " << usage_error_text(e, commands) << " (--help lists the options)\n";
    return code(rota::ExitCode::bad_input);
  }

  if (app.got_subcommand("schema")) return rota::app::run_schema();
  if (app.got_subcommand("check")) return rota::app::run_check(check_file);
  bo.plots = !blade_no_plots;
  if (*modes_count || *fan_count) bo.count = count;
  if (app.got_subcommand("static")) return rota::app::run_static(bo);
  if (app.got_subcommand("modes")) return rota::app::run_modes(bo);
  if (app.got_subcommand("fan")) return rota::app::run_fan(bo);
  if (app.got_subcommand("hover")) return rota::app::run_hover(bo);
  fl.plots = !flight_no_plots;
  if (app.got_subcommand("trim")) return rota::app::run_trim(fl);
  if (app.got_subcommand("floquet")) return rota::app::run_floquet(fl);
  if (app.got_subcommand("optimize")) {
    op.plots = !optimize_no_plots;
    return rota::app::run_optimize(op);
  }
  if (app.got_subcommand("sweep")) {
    sw.plots = !sweep_no_plots;
    return rota::app::run_sweep(sw);
  }
  so.plots = !no_plots;
  if (*order_opt) so.order = order;
  return rota::app::run_section(so);
}

// Every exception ends here with a message in the program's words and the documented exit code;
// a library's own text only ever follows as the detail.
int run_reporting_errors(int argc, char** argv) {
  try {
    const int rc = run(argc, argv);
    rota::app::check_stdout();  // the last of the results reached their reader
    return rc;
  } catch (const rota::app::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return code(rota::ExitCode::bad_input);
  } catch (const rota::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return code(rota::ExitCode::bad_input);
  } catch (const rota::ConvergenceError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return code(rota::ExitCode::not_converged);
  } catch (const rota::ResourceError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return code(rota::ExitCode::other);
  } catch (const YAML::Exception& e) {
    // the case file is read through the schema, which reports every problem located; a value that
    // still cannot be read is bad input all the same
    std::cerr << "error: the case file has a value that cannot be read";
    if (e.mark.line >= 0) std::cerr << " (line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ")";
    std::cerr << ": YAML reader: " << e.msg << "\n";
    return code(rota::ExitCode::bad_input);
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "error: internal error while writing a JSON result (JSON library: " << e.what() << ")\n";
    return code(rota::ExitCode::other);
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory: the analysis needs more memory than this machine has; use coarser "
                 "section meshes or fewer modes, harmonics, azimuths or Floquet samples\n";
    return code(rota::ExitCode::other);
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: file system: " << e.what() << "\n";
    return code(rota::ExitCode::other);
  } catch (const std::logic_error& e) {  // a broken precondition: a fault of the program, not of the case
    std::cerr << "error: internal error: " << e.what() << "\n";
    return code(rota::ExitCode::other);
  } catch (const std::exception& e) {  // the program's own run-time failures (an output not written, ...)
    std::cerr << "error: " << e.what() << "\n";
    return code(rota::ExitCode::other);
  } catch (...) {
    std::cerr << "error: unknown internal error\n";
    return code(rota::ExitCode::other);
  }
}

}  // namespace

int main(int argc, char** argv) {
  rota::app::install_checked_stdout();
  // A file grown past the size limit (ulimit -f) is a write error with its reason, not a kill.
  std::signal(SIGXFSZ, SIG_IGN);
  // Logs go to stderr so that stdout carries only results (tables or the JSON document).
  rota::numerics::single_threaded_blas();  // ROTA parallelizes over points itself (numerics/blas_threads.hpp)
  auto logger = spdlog::stderr_logger_mt("rota");
  logger->set_pattern("%l: %v");
  spdlog::set_default_logger(logger);
  const int rc = run_reporting_errors(argc, argv);
  try {
    rota::app::check_stdout();  // what an error path printed before it failed
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return rc != 0 ? rc : code(rota::ExitCode::other);
  }
  return rc;
}
