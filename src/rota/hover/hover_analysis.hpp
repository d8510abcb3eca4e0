#pragma once
// One hover point (docs/theory-hover.md §4-5): the coupled aeroelastic equilibrium, then the stability of the
// motion about it. What `rota hover` and `rota sweep` run.
#include "rota/hover/aeroelastic_stability.hpp"
#include "rota/hover/hover_equilibrium.hpp"

#include <string>
#include <vector>

namespace rota::hover {

struct HoverAnalysis {
  HoverResult equilibrium;
  StabilityResult stability;
};

HoverAnalysis hover_analysis(const beam::StructuralCase& c, const HoverOptions& hover,
                             const StabilityOptions& stability);

// One point of a hover sweep by continuation.
struct HoverSweepPoint {
  bool ok = false;
  std::string error;  // why not, when !ok (a ConvergenceError's message)
  HoverAnalysis analysis;
};

// A sweep of one blade in hover (a collective or thrust sweep: points[k] the options of point k)
// by continuation: each equilibrium starts from the converged one before it (HoverStart; from
// the undeformed blade when that fails or at a run's first point). On `threads` threads each
// thread continues along its own chain of neighbouring points (continuation_schedule.hpp), so
// the results depend on the thread count only to the equilibrium's tolerance. A point that does not converge is
// recorded and the next starts afresh.
std::vector<HoverSweepPoint> hover_continuation(const beam::StructuralCase& c, const std::vector<HoverOptions>& points,
                                                const StabilityOptions& stability, int threads = 1);

}  // namespace rota::hover
