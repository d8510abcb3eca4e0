#pragma once
// The analyses `rota sweep --analysis NAME` can repeat over the values of a parameter: each turns
// one edited case, resolved into its structural model, into a sweep point (named scalars,
// eigenvalues with their eigenvectors).
//
// To add one (e.g. `hover`):
//   1. write, beside the command it belongs to (cmd_hover.cpp),
//        study::SweepPoint hover_sweep_point(const BladeRun& run) {
//          const hover::HoverAnalysis h =
//              hover::hover_analysis(run.structure, run.spec.aero.hover, run.spec.aero.stability);
//          study::SweepPoint p;
//          p.scalars = {{"collective_deg", h.equilibrium.collective_deg}, {"ct_over_sigma", ...}};
//          for (const hover::Eigenvalue& e : h.stability.eigenvalues)
//            p.eigen.push_back({e.label, e.s.real(), e.s.imag(), e.damping_ratio, e.shape});
//          return p;  // a ConvergenceError thrown here records the point as failed
//        }
//      It is called from several threads at once, each on its own run.
//   2. declare it below, and add its line to the table in sweep_analyses.cpp, before `modes`:
//        {"hover", "hover equilibrium and stability", "hover", hover_sweep_point, input::aeroelastic_case},
//      The third field makes it the default of cases with a top-level `hover` key; the last one
//      builds run.structure from the edited case (input::structural_case when left out).
#include <functional>
#include <string>
#include <vector>

#include "cmd_common.hpp"
#include "rota/study/sweep.hpp"

namespace rota::app {

struct SweepAnalysis {
  using Structure = std::function<beam::StructuralCase(const input::Case&, const input::BladeSpec&)>;
  std::string name;      // --analysis NAME
  std::string what;      // one line, for the table's title
  std::string case_key;  // the default for cases with this top-level key ("": never by key)
  std::function<study::SweepPoint(const BladeRun&)> point;
  // The structural model of the case (sections analysed, a uniform blade tuned); may throw
  // ConvergenceError, which fails the point.
  Structure structure = [](const input::Case& c, const input::BladeSpec& s) { return input::structural_case(c, s); };
  // follow the eigenvalues across the sweep by their labels first (study::track_modes)
  bool follow_labels = false;
  // when set, the sweep runs by continuation (study::run_sweep_continued): each point of a
  // thread's run started from its predecessor's solution
  std::function<study::SweepPoint(const BladeRun&, study::SweepState&)> continued;
};

// Every analysis, the defaults by key first.
const std::vector<SweepAnalysis>& sweep_analyses();
std::vector<std::string> sweep_analysis_names();
// The analysis called `name`; InputError naming the known ones otherwise.
const SweepAnalysis& sweep_analysis(const std::string& name);
// Without --analysis: the first analysis whose case_key is in the case, else `modes`.
const SweepAnalysis& default_sweep_analysis(const input::Case& c);

// `modes`: eigenvalues 0 + i frequency per rev (Hz when the rotor does not turn), undamped, the
// mode shapes as eigenvectors; scalars tip_u1, tip_u2, tip_u3, tip_twist of the equilibrium.
study::SweepPoint modes_sweep_point(const BladeRun& run);
// `hover`: the lowest 12 eigenvalues of the hover stability with their eigenvectors; scalars
// collective_deg, ct_over_sigma, inflow, tip_u1, tip_u2, tip_u3, tip_twist, stable (1 or 0).
study::SweepPoint hover_sweep_point(const BladeRun& run);
study::SweepPoint hover_sweep_point_continued(const BladeRun& run, study::SweepState& state);
// `trim`: no eigenvalues; scalars collective_deg, cyclic_cos_deg, cyclic_sin_deg, shaft_angle_deg,
// inflow, ct_over_sigma, the nondimensional N_b/rev hub loads Fx..Mz_nbrev and objective.
study::SweepPoint trim_sweep_point(const BladeRun& run);
// `floquet`: as `trim`, and the Floquet exponents (eigenvectors: their modal displacement part).
study::SweepPoint floquet_sweep_point(const BladeRun& run);
// `static`: no eigenvalues; scalars tip_u1, tip_u2, tip_u3, tip_twist, tip_slope_flap,
// tip_slope_lag and iterations (Newton, all load steps).
study::SweepPoint static_sweep_point(const BladeRun& run);

}  // namespace rota::app
