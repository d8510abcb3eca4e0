#include "rota/analysis/hover_analysis.hpp"

#include <algorithm>
#include <thread>

#include "rota/core/error.hpp"

namespace rota::analysis {

HoverAnalysis hover_analysis(const beam::StructuralCase& c, const HoverOptions& hover,
                             const StabilityOptions& stability) {
  HoverAnalysis a;
  a.equilibrium = solve_hover(c, hover);
  a.stability = aeroelastic_stability(*a.equilibrium.model, a.equilibrium.equilibrium.q, stability);
  return a;
}

std::vector<HoverSweepPoint> hover_continuation(const beam::StructuralCase& c, const std::vector<HoverOptions>& points,
                                                const StabilityOptions& stability, int threads) {
  const int n = int(points.size()), runs = std::clamp(threads, 1, std::max(1, n));
  std::vector<HoverSweepPoint> out(points.size());
  auto run = [&](int first, int last) {
    std::optional<HoverStart> start;
    for (int k = first; k < last; ++k) {
      HoverOptions o = points[std::size_t(k)];
      o.start = start;
      HoverSweepPoint& p = out[std::size_t(k)];
      try {
        p.analysis = hover_analysis(c, o, stability);
        p.ok = true;
        const HoverResult& e = p.analysis.equilibrium;
        start = HoverStart{e.equilibrium.q, e.inflow, e.collective_deg};
      } catch (const ConvergenceError& err) {
        p.error = err.what();
        start.reset();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int r = 1; r < runs; ++r) pool.emplace_back(run, n * r / runs, n * (r + 1) / runs);
  run(0, n / runs);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace rota::analysis
