// Timing of the two sweeps that re-read their case at every point (what `rota sweep` does, so that
// everything derived from the parameter follows it), with the results that the parameter does not
// touch found again (cached:1: the section cache, input/section_cache.hpp, and the tuned-blade cache,
// input/blade_case.hpp) or computed again at every point (cached:0, both caches emptied first):
//  - two_cell_collective_40: examples/hover/composite_two_cell_hover.yaml (the two-cell graphite/
//    epoxy spar, its section a 2-D mesh analysed by the section solver), 40 values of C_T/sigma
//    0.02-0.10, modal stability on 6 modes, each equilibrium from its neighbour's;
//  - uniform_collective_40: examples/hover_isotropic_stiff_inplane.yaml (a `uniform:` blade tuned
//    to its rotating frequencies), 40 collectives 0-12 deg, the case's full stability.
// One thread. The parameter changes neither the section nor the tuning, so with the caches the
// whole sweep costs one section analysis (or one tuning) and 40 hover points.
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <sstream>
#include <string>

#include "rota/hover/hover_analysis.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/section_cache.hpp"

namespace {

using namespace rota;

// the per-point "section analysed" lines would drown the table
const bool quiet = (spdlog::set_level(spdlog::level::warn), true);

std::string example(const std::string& name) {
  std::ifstream in(std::string(ROTA_SOURCE_DIR) + "/examples/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void sweep(benchmark::State& state, const std::string& name, const std::string& param, double lo, double hi,
           bool modal) {
  const std::string text = example(name);
  const bool cached = state.range(0) == 1;
  long analyses = 0, tunings = 0;  // in the last sweep
  auto empty_caches = [&] {
    analyses += input::section_cache_stats().misses, tunings += input::tuned_blade_cache_stats().misses;
    input::clear_section_cache();
    input::clear_tuned_blade_cache();
  };
  for (auto _ : state) {
    empty_caches();
    analyses = tunings = 0;
    hover::HoverStart start;
    bool have_start = false;
    for (int i = 0; i < 40; ++i) {
      if (!cached) empty_caches();
      const input::Case c = input::parse_case(input::with_parameter(text, name, param, lo + (hi - lo) * i / 39.0), name);
      const input::BladeSpec spec = input::required_blade(c);
      hover::HoverOptions o = spec.aero.hover;
      if (have_start) o.start = start;
      hover::StabilityOptions so = spec.aero.stability;
      if (modal) so.method = hover::StabilityMethod::modal, so.modes = 6;
      const hover::HoverAnalysis h = hover::hover_analysis(input::aeroelastic_case(c, spec), o, so);
      start = hover::HoverStart{h.equilibrium.equilibrium.q, h.equilibrium.inflow, h.equilibrium.collective_deg};
      have_start = true;
      benchmark::DoNotOptimize(h.stability.eigenvalues.front().s);
    }
  }
  empty_caches();
  state.counters["section_analyses"] = double(analyses);
  state.counters["tunings"] = double(tunings);
}

void BM_two_cell_collective_40(benchmark::State& state) {
  sweep(state, "hover/composite_two_cell_hover.yaml", "hover.ct_over_sigma", 0.02, 0.10, true);
}
void BM_uniform_collective_40(benchmark::State& state) {
  sweep(state, "hover_isotropic_stiff_inplane.yaml", "hover.collective_deg", 0.0, 12.0, false);
}

}  // namespace

BENCHMARK(BM_two_cell_collective_40)->Arg(1)->Arg(0)->ArgName("cached")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_uniform_collective_40)->Arg(1)->Arg(0)->ArgName("cached")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
