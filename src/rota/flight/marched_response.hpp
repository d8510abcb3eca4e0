#pragma once
// The periodic response of a trimmed rotor again, by time marching at its trimmed controls from
// the rest state, in place of the harmonic balance's: an independent solution of the same
// equations (`rota trim --method time-marching`).
#include <functional>

#include "rota/flight/forward_flight.hpp"
#include "rota/flight/time_marching.hpp"

namespace rota::flight {

// The library's choices for marching this blade: RK4 at the Floquet step rule for a basis of
// modes alone; with the axial dofs in the basis (stiff), generalized-alpha at 252 steps per rev,
// which puts the 4/rev hub loads within 0.5 % of the balance, to a periodicity of 1e-9 by
// shooting or 1e-7 by the plain march (which stalls near the scheme's own error).
TimeMarchingOptions time_marching_defaults(const ForwardFlightResult& trimmed, PeriodicSolver solver);

// Marches `trimmed` to its periodic response with `options` and replaces its response, hub loads
// and tip samples by the marched ones (controls and trim unchanged). Throws ConvergenceError when
// the periodicity is not reached.
TimeMarchingResult replace_response_by_time_marching(ForwardFlightResult& trimmed, const TimeMarchingOptions& options);

}  // namespace rota::flight
