#pragma once
// One hover point (MODEL.md 9.4): the coupled aeroelastic equilibrium, then the stability of the
// motion about it. What `rota hover` and `rota sweep` run.
#include "rota/analysis/aeroelastic_stability.hpp"
#include "rota/analysis/hover_equilibrium.hpp"

namespace rota::analysis {

struct HoverAnalysis {
  HoverResult equilibrium;
  StabilityResult stability;
};

HoverAnalysis hover_analysis(const beam::StructuralCase& c, const HoverOptions& hover,
                             const StabilityOptions& stability);

}  // namespace rota::analysis
