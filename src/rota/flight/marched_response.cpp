#include "rota/flight/marched_response.hpp"

namespace rota::flight {

TimeMarchingOptions time_marching_defaults(const ForwardFlightResult& r, PeriodicSolver solver) {
  TimeMarchingOptions to;
  to.solver = solver;
  to.harmonics = r.harmonics;
  to.load_samples = r.azimuths;
  if (r.blade->basis().size() > r.blade->basis().mode_count) {
    to.scheme = TimeScheme::newmark;  // implicit: the axial dofs are stiff
    to.steps_per_rev = 252;           // 4/rev hub loads within 0.5 % of the balance
    to.tolerance = solver == PeriodicSolver::march ? 1e-7 : 1e-9;
  }
  return to;
}

TimeMarchingResult replace_response_by_time_marching(ForwardFlightResult& r, const TimeMarchingOptions& to) {
  TimeMarchingResult tm =
      march_to_periodic(*r.blade, r.controls, r.condition.advance_ratio, Eigen::VectorXd::Zero(r.blade->modes()), to);
  r.response = tm.response;
  r.hub = hub_loads(tm.root, r.hub.blades, int(r.hub.harmonics.size()));
  for (TipSample& t : r.tip) {
    const beam::NodeDeflection d = r.blade->model().deflections(r.blade->physical(r.response.value(t.psi))).back();
    t.lag = d.u2, t.flap = d.u3, t.twist = d.twist;
  }
  return tm;
}

}  // namespace rota::flight
