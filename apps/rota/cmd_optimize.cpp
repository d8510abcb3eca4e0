// `rota optimize`: the blade design of lowest vibratory hub loads in forward flight under
// frequency and stability constraints (docs/optimization.md). One progress line per iteration;
// with -o, result.json, history.csv, the plots, and checkpoint.json after every iteration, from
// which --resume continues (by replay: the algorithms are deterministic). SIGINT or SIGTERM stops
// the run after the current iteration, its checkpoint written: exit 130.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cmd_common.hpp"
#include "progress.hpp"
#include "rota/core/version.hpp"
#include "rota/input/design_case.hpp"
#include "rota/input/json_text.hpp"
#include "rota/input/optimization_case.hpp"
#include "rota/optimize/evaluation_log.hpp"
#include "rota/optimize/optimizer.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/optimization_output.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"

namespace rota::app {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal = s; }

constexpr const char* kCheckpoint = "checkpoint.json";

optimize::Evaluation to_evaluation(const optimize::DesignReport& r) {
  optimize::Evaluation e;
  e.ok = r.ok;
  e.failure = r.failure;
  if (!r.ok) return e;
  e.objective = r.objective;
  e.constraints.resize(Eigen::Index(r.constraints.size()));
  for (std::size_t k = 0; k < r.constraints.size(); ++k) e.constraints(Eigen::Index(k)) = r.constraints[k].g;
  e.has_gradient = r.has_gradient;
  if (r.has_gradient) e.objective_gradient = r.objective_gradient, e.constraint_jacobian = r.constraint_jacobian;
  return e;
}

void print_report(const std::string& title, const optimize::DesignReport& r,
                  const std::vector<optimize::DesignVariable>& vars) {
  std::cout << title << ":";
  for (std::size_t i = 0; i < vars.size(); ++i) std::cout << fmt::format("  {} {:.4f}", vars[i].name, r.x(Eigen::Index(i)));
  std::cout << "\n";
  if (!r.ok) {
    std::cout << "  analysis failed: " << r.failure << "\n";
    return;
  }
  std::cout << fmt::format("  objective J = {:.5f}; {}\n", r.objective, r.feasible() ? "feasible" : "INFEASIBLE");
  const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (std::size_t c = 0; c < r.conditions.size(); ++c) {
    const flight::Load6 a = r.conditions[c].amplitude();
    std::cout << fmt::format("  mu {:.3f}: hub loads (nondimensional)", r.conditions[c].advance_ratio);
    for (int k = 0; k < 6; ++k) std::cout << fmt::format(" {} {:.4e}", names[k], a(k));
    std::cout << "\n";
  }
  for (const optimize::ConstraintValue& c : r.constraints)
    std::cout << fmt::format("  {:<34} value {:>10.5f}  limit {:>9.4f}  g {:>10.3e}  {}\n", c.name, c.value, c.limit,
                             c.g, c.satisfied ? "ok" : "VIOLATED");
}

}  // namespace

int run_optimize(const OptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BladeRun run = read_blade_run(o.case_file);
  input::OptimizationSpec spec = input::read_optimization(run.c, run.text, run.spec);
  const std::vector<optimize::DesignVariable> vars = spec.problem.variables;
  const std::string out_dir = !o.out_dir.empty() ? o.out_dir : o.resume_dir;

  // the checkpoint to resume from, checked against this case before any analysis
  std::vector<optimize::LoggedEvaluation> saved;
  const std::string sha = sha256_hex(run.text);
  if (!o.resume_dir.empty()) {
    const std::filesystem::path cp = std::filesystem::path(o.resume_dir) / kCheckpoint;
    const std::string text = read_file(cp.string());
    try {
      const nlohmann::json j = nlohmann::json::parse(text);
      if (j.at("input_sha256").get<std::string>() != sha)
        throw InputError(SourceLocation{cp.string(), 0, 0},
                         "the checkpoint belongs to another case file (its input_sha256 differs): resume with the "
                         "case it was written for, or start afresh without --resume");
      saved = optimize::evaluation_log_from_json(j.at("log"));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(SourceLocation{cp.string(), 0, 0}, std::string("not a ROTA checkpoint: ") + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{cp.string(), 0, 0}, std::string("not a ROTA checkpoint: ") + e.what());
    }
    spdlog::info("resuming from {} ({} evaluations saved)", cp.string(), saved.size());
  }
  // the checkpoint is read from DIR; this run's files, the checkpoints among them, go to the new set
  std::optional<output::OutputSet> out = open_outputs(out_dir);

  spdlog::info("baseline design: forward flight, Floquet and frequencies");
  std::unique_ptr<optimize::DesignEvaluator> evaluator;
  {
    QuietLogs quiet;  // the section analyses of every design would bury the progress
    try {
      evaluator = std::make_unique<optimize::DesignEvaluator>(
          spec.problem, input::design_builder(run.text, run.c.file, vars), o.threads);
    } catch (const optimize::UnknownModeError& e) {
      throw InputError(spec.frequency_modes.at(std::size_t(e.constraint)), e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{run.c.file, 0, 0}, e.what());
    }
  }
  const optimize::DesignReport& base = evaluator->baseline();
  if (!o.json) print_report("Baseline", base, vars);
  if (!base.feasible()) spdlog::warn("the baseline design is infeasible: the optimizer seeks a feasible design first");

  // the problem the optimizer sees; every report kept for the outputs
  std::vector<optimize::DesignReport> reports;
  optimize::Problem problem;
  const Eigen::Index n = Eigen::Index(vars.size());
  problem.lower.resize(n), problem.upper.resize(n), problem.initial.resize(n), problem.scale.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const optimize::DesignVariable& v = vars[std::size_t(i)];
    problem.lower(i) = v.lower, problem.upper(i) = v.upper, problem.initial(i) = v.initial, problem.scale(i) = v.scale;
  }
  problem.constraint_count = evaluator->constraint_count();
  problem.evaluate = [&](const Eigen::VectorXd& x, bool gradient) {
    QuietLogs quiet;
    optimize::DesignReport r = evaluator->evaluate(x, gradient);
    const optimize::Evaluation e = to_evaluation(r);
    reports.push_back(std::move(r));
    return e;
  };
  optimize::EvaluationLog log(std::move(saved));
  const optimize::Problem logged = log.wrap(problem);

  const optimize::BladeDesignProblem& bp = spec.problem;
  optimize::Options oo;
  oo.algorithm = bp.optimizer.algorithm;
  oo.max_iterations = bp.optimizer.max_iterations;
  oo.tolerance = bp.optimizer.tolerance;
  oo.constraint_tolerance = optimize::kFeasibility;
  oo.move_limit = bp.optimizer.move_limit;
  oo.move_floor = bp.optimizer.move_floor;
  auto write_checkpoint = [&] {
    if (!out) return;
    nlohmann::json j = {{"rota_version", kVersion}, {"case", run.c.file}, {"input_sha256", sha},
                        {"log", optimize::evaluation_log_to_json(log.entries())}};
    output::write_file_atomic(out->path() / kCheckpoint, j.dump() + "\n");
    out->keep_on_failure(
        fmt::format("it holds the optimization's checkpoint: --resume {} continues from it", out->path().string()));
  };
  const auto previous_int = std::signal(SIGINT, on_signal);
  const auto previous_term = std::signal(SIGTERM, on_signal);
  oo.on_iteration = [&](const optimize::Iteration& it) {
    std::cerr << fmt::format("info: iteration {:3d}  J {:.6f}  max g {:+.3e}  step {:.3g}  evaluations {}  {:.1f} s{}{}\n",
                             it.iteration, it.objective, it.max_constraint, it.step, it.evaluations,
                             seconds_since(t0), it.failed_trial ? "  (analysis failed)" : "",
                             it.note.empty() ? "" : "  " + it.note);
    write_checkpoint();
    return g_signal == 0;
  };
  spdlog::info("optimizer {}: {} variables, {} constraints, at most {} iterations", oo.algorithm, n,
               problem.constraint_count, oo.max_iterations);
  const optimize::Result res = optimize::minimize(logged, oo);
  write_checkpoint();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);

  // the optimum's report: kept from its evaluation, or analysed again (a replayed one)
  optimize::DesignReport best;
  bool found = false;
  for (auto it = reports.rbegin(); it != reports.rend() && !found; ++it)
    if (it->x == res.x) best = *it, found = true;
  if (!found) {
    QuietLogs quiet;
    best = evaluator->evaluate(res.x, false);
  }

  input::Json body = {{"algorithm", oo.algorithm},
                   {"variables", input::Json::array()},
                   {"baseline", output::design_report_json(base, vars)},
                   {"optimum", output::design_report_json(best, vars)},
                   {"converged", res.converged},
                   {"reason", res.reason},
                   {"iterations", res.iterations},
                   {"evaluations", res.evaluations},
                   {"evaluations_replayed", log.replayed()},
                   {"history", output::history_json(res.history, vars)}};
  for (const optimize::DesignVariable& v : vars)
    body["variables"].push_back({{"name", v.name}, {"path", v.path}, {"lower", v.lower}, {"upper", v.upper},
                                 {"initial", v.initial}, {"scale", v.scale}});
  const input::Json doc = result_document("optimize", run, seconds_since(t0), body);
  output::require_finite(doc);
  if (!o.json) {
    std::cout << "\n";
    print_report("Optimum", best, vars);
    std::cout << fmt::format("\n{} after {} iterations, {} evaluations: {}\n", res.converged ? "Converged" : "Stopped",
                             res.iterations, res.evaluations, res.reason);
  }
  if (out) {
    output::write_history_csv(out->path() / "history.csv", res.history, vars);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) output::draw_optimization_plots(out->path());
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);  // an interrupted run's too: its checkpoint and result are whole
  if (g_signal != 0) {
    spdlog::warn("interrupted: the checkpoint is in {}; continue with --resume {}", out_dir.empty() ? "(no -o)" : out_dir,
                 out_dir.empty() ? "DIR" : out_dir);
    return 130;
  }
  return 0;
}

}  // namespace rota::app
