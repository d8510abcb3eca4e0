#include "rota/analysis/hover_analysis.hpp"

namespace rota::analysis {

HoverAnalysis hover_analysis(const beam::StructuralCase& c, const HoverOptions& hover,
                             const StabilityOptions& stability) {
  HoverAnalysis a;
  a.equilibrium = solve_hover(c, hover);
  a.stability = aeroelastic_stability(*a.equilibrium.model, a.equilibrium.equilibrium.q, stability);
  return a;
}

}  // namespace rota::analysis
