#pragma once
// The forward-flight keys of a case file: `flight` (advance ratio, the helicopter, the kind of
// trim) and `solution` (modal basis, harmonics, Floquet integration). Read and checked with the
// blade; every problem an InputError at its node.
#include <optional>
#include <string>

#include "rota/flight/flight.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/input/schema.hpp"

namespace rota::input {

struct FlightSpecs {
  std::optional<flight::FlightCondition> flight;  // absent: no `flight` block
  flight::ForwardFlightOptions solution;
  int floquet_steps = 0;                         // steps per rev of the monodromy (0: automatic)
  int floquet_samples = 24;                      // linearization azimuths (0: every RK4 node)
  flight::MonodromyIntegrator floquet_integrator = flight::MonodromyIntegrator::automatic;
};

// A `flight` map (its schema "flight") read into the condition.
flight::FlightCondition read_flight_condition(const Fields& flight);

// `root` is the case map; `has_aero` whether the case has `aero` (forward flight needs it); `blades`
// the rotor's blade count (the balance azimuths are a multiple of it).
FlightSpecs read_flight_specs(const Fields& root, const std::string& file, bool has_aero, int blades);

}  // namespace rota::input
