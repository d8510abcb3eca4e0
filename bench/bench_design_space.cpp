// Timing of the forward-flight solution across the optimizer's design space: each of the 40
// designs of the fixed-seed Latin hypercube on the two-cell composite blade at mu = 0.3
// (tests/design_space.hpp), the whole solution from the case text (section analyses, hover
// reference, modes, trim), one thread, one run each (design:i is the i-th of the hypercube,
// numbered from 0). Counter trimmed: 1 when it trims, 0 when it stops (its reason is the test's,
// tests/verification/test_design_space_trim.cpp). Target: none over 10 s.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <spdlog/spdlog.h>

#include "../tests/design_space.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/design_case.hpp"
#include "rota/input/section_cache.hpp"

namespace {

using namespace rota;

struct Space {
  std::string text, file;
  std::vector<Eigen::Vector4d> designs;
};
const Space& space() {
  static const Space s = [] {
    Space s;
    s.file = std::string(ROTA_SOURCE_DIR) + "/examples/forward_flight/composite_two_cell_baseline.yaml";
    std::ifstream in(s.file, std::ios::binary);
    std::ostringstream t;
    t << in.rdbuf();
    s.text = t.str();
    s.designs = test::design_space_latin_hypercube(40);
    return s;
  }();
  return s;
}

void BM_design_space_trim(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const Space& s = space();
  const Eigen::Vector4d x = s.designs.at(std::size_t(state.range(0)));
  double trimmed = 0.0;
  for (auto _ : state) {
    input::clear_section_cache();  // each design as a fresh run would see it
    const optimize::DesignBuilder build = input::design_builder(s.text, s.file, test::design_space_variables());
    const flight::ForwardFlightOptions fo = input::required_blade(input::parse_case(s.text, s.file)).flight.solution;
    try {
      const flight::DesignPoint d = build(x);
      benchmark::DoNotOptimize(flight::solve_forward_flight(d.structure, d.flight, fo).controls.collective);
      trimmed = 1.0;
    } catch (const ConvergenceError&) {
      trimmed = 0.0;
    }
  }
  state.counters["trimmed"] = trimmed;
}

}  // namespace

BENCHMARK(BM_design_space_trim)->DenseRange(0, 39)->ArgName("design")->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
