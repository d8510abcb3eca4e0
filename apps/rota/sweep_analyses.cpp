#include "sweep_analyses.hpp"

#include <complex>

#include "rota/beam/blade_model.hpp"
#include "rota/core/error.hpp"
#include "rota/structure/free_vibration.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::app {
namespace {

// The default of SweepAnalysis::structure, spelled out for the rows that set the fields after it.
beam::StructuralCase structural_model(const input::Case& c, const input::BladeSpec& s) {
  return input::structural_case(c, s);
}

}  // namespace

const std::vector<SweepAnalysis>& sweep_analyses() {
  static const std::vector<SweepAnalysis> table = {
      {"trim", "forward flight: trim, response, hub loads", "flight", trim_sweep_point, input::aeroelastic_case, false, {}},
      {"floquet", "forward flight: trim and Floquet stability", "", floquet_sweep_point, input::aeroelastic_case, true, {}},
      {"hover", "hover equilibrium and stability", "hover", hover_sweep_point, input::aeroelastic_case, false,
       hover_sweep_point_continued},
      {"modes", "free vibration about the static equilibrium", "", modes_sweep_point, structural_model, false, {}},
      {"static", "static equilibrium: tip deflections", "", static_sweep_point, structural_model, false, {}},
  };
  return table;
}

std::vector<std::string> sweep_analysis_names() {
  std::vector<std::string> names;
  for (const SweepAnalysis& a : sweep_analyses()) names.push_back(a.name);
  return names;
}

const SweepAnalysis& sweep_analysis(const std::string& name) {
  std::string known;
  for (const SweepAnalysis& a : sweep_analyses()) {
    if (a.name == name) return a;
    known += (known.empty() ? "" : ", ") + a.name;
  }
  throw InputError({"--analysis", 0, 0}, name + ": no such analysis; one of " + known);
}

const SweepAnalysis& default_sweep_analysis(const input::Case& c) {
  for (const SweepAnalysis& a : sweep_analyses()) {
    if (!a.case_key.empty() && c.root.IsMap() && c.root[a.case_key].IsDefined()) return a;
  }
  return sweep_analysis("modes");
}

namespace {

std::vector<std::pair<std::string, double>> tip_scalars(const beam::NodeDeflection& tip) {
  return {{"tip_u1", tip.u1}, {"tip_u2", tip.u2}, {"tip_u3", tip.u3}, {"tip_twist", tip.twist}};
}

}  // namespace

study::SweepPoint modes_sweep_point(const BladeRun& run) {
  const beam::BladeModel model(run.structure);
  const structure::ModesResult r = structure::solve_modes(model, run.spec.modes);
  study::SweepPoint p;
  p.scalars = tip_scalars(r.equilibrium.tip);
  const bool turning = run.structure.rotor.rpm > 0;  // at rest there is no rev to divide by
  for (const structure::Mode& m : r.modes) {
    p.eigen.push_back({m.label, 0.0, turning ? m.frequency_per_rev : m.frequency_hz, 0.0,
                       m.shape.cast<std::complex<double>>()});
  }
  return p;
}

study::SweepPoint static_sweep_point(const BladeRun& run) {
  const beam::BladeModel model(run.structure);
  const structure::StaticResult r = structure::solve_static(model);
  study::SweepPoint p;
  p.scalars = tip_scalars(r.tip);
  p.scalars.insert(p.scalars.end(), {{"tip_slope_flap", r.tip.slope_flap},
                                     {"tip_slope_lag", r.tip.slope_lag},
                                     {"iterations", double(r.iterations)}});
  return p;
}

}  // namespace rota::app
