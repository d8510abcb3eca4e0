// Timing of the structural optimization's pieces on the O1 case (examples/optimization/o1_j1.yaml:
// the two-cell composite soft-in-plane blade at mu = 0.3, 8 modes + axial dofs, 8 harmonics,
// Floquet with 24 coefficient samples), at a design off the symmetric baseline (Lambda_h = 10,
// Lambda_v = -5, sweep 12, anhedral 4 deg):
//  - evaluation/threads:T: one design evaluation with all gradients (4 variables; the objective,
//    two frequency windows and the Floquet envelope), T threads for the variables' pieces.
//    Counters: the split (analysis: trim + Floquet; sensitivities: the direct hub-load and
//    Floquet derivatives; frequencies: their re-analyses).
//  - value: the same design without gradients.
// Targets: an evaluation with gradients under 1.5 s on one core; T = 2 at least 1.7 x faster.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/design_case.hpp"
#include "rota/input/optimization_case.hpp"
#include "rota/optimize/design_evaluation.hpp"

namespace {

using namespace rota;

std::unique_ptr<optimize::DesignEvaluator> o1_evaluator(int threads) {
  const std::string file = std::string(ROTA_SOURCE_DIR) + "/examples/optimization/o1_j1.yaml";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const input::Case c = input::parse_case(text, file);
  input::OptimizationSpec spec = input::read_optimization(c, text, input::required_blade(c));
  optimize::DesignBuilder b = input::design_builder(text, file, spec.problem.variables);
  return std::make_unique<optimize::DesignEvaluator>(std::move(spec.problem), std::move(b), threads);
}

Eigen::VectorXd off_baseline() {
  Eigen::VectorXd x(4);
  x << 10.0, -5.0, 12.0, 4.0;
  return x;
}

void BM_evaluation(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const auto ev = o1_evaluator(int(state.range(0)));
  optimize::DesignReport r;
  int k = 0;
  for (auto _ : state) {
    // a design not evaluated before (the evaluator keeps the last one's analyses)
    Eigen::VectorXd x = off_baseline();
    x(0) += 0.01 * ++k;
    r = ev->evaluate(x, true);
    if (!r.ok) state.SkipWithError(r.failure.c_str());
  }
  state.counters["analysis_s"] = r.analysis_seconds;
  state.counters["sensitivities_s"] = r.sensitivity_seconds;
  state.counters["frequencies_s"] = r.frequency_seconds;
}
BENCHMARK(BM_evaluation)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void BM_value(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const auto ev = o1_evaluator(1);
  int k = 0;
  for (auto _ : state) {
    Eigen::VectorXd x = off_baseline();
    x(0) += 0.01 * ++k;
    benchmark::DoNotOptimize(ev->evaluate(x, false));
  }
}
BENCHMARK(BM_value)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
