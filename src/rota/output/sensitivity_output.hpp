#pragma once
// The sensitivities of `rota trim --sensitivity`: their JSON and CSV (docs/theory-sensitivities.md).
#include <filesystem>

#include "rota/flight/flight_sensitivity.hpp"
#include "rota/input/schema.hpp"

namespace rota::output {

// {method, units, baseline {OUTPUT: value}, setup_s, wall_time_s, parameters: [{name, value,
// step, seconds, derivatives {OUTPUT: d OUTPUT / d parameter}}]}; OUTPUT the names of
// flight::FlightOutputs (controls in rad, hub loads N_b/rev nondimensional).
input::Json sensitivity_json(const flight::FlightSensitivity& s);

// DIR/sensitivities.csv: one row per parameter: parameter, value, step, then the derivatives.
void write_sensitivity_csv(const std::filesystem::path& dir, const flight::FlightSensitivity& s);

}  // namespace rota::output
