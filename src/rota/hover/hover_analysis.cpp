#include "rota/hover/hover_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "rota/core/error.hpp"
#include "rota/numerics/continuation_schedule.hpp"

namespace rota::hover {

HoverAnalysis hover_analysis(const beam::StructuralCase& c, const HoverOptions& hover,
                             const StabilityOptions& stability) {
  HoverAnalysis a;
  a.equilibrium = solve_hover(c, hover);
  if (hover.progress)
    hover.progress(fmt::format("  equilibrium in {} iterations; the {} stability about it ({} dofs)",
                               a.equilibrium.equilibrium.iterations,
                               stability.method == StabilityMethod::full ? "full-system" : "modal",
                               a.equilibrium.model->dofs()));
  a.stability = aeroelastic_stability(*a.equilibrium.model, a.equilibrium.equilibrium.q, stability);
  return a;
}

std::vector<HoverSweepPoint> hover_continuation(const beam::StructuralCase& c, const std::vector<HoverOptions>& points,
                                                const StabilityOptions& stability, int threads) {
  const int n = int(points.size()), workers = std::clamp(threads, 1, std::max(1, n));
  std::vector<HoverSweepPoint> out(points.size());
  numerics::ContinuationSchedule schedule(n, workers);  // each worker a chain of neighbours
  auto run = [&](int w) {
    std::optional<HoverStart> start;
    for (int k; (k = schedule.next(w)) >= 0;) {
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
  for (int w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace rota::hover
