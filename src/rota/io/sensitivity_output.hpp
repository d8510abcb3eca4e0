#pragma once
// The sensitivities of `rota trim --sensitivity`: their JSON and CSV (docs/theory-sensitivities.md).
#include <filesystem>

#include "rota/analysis/flight_sensitivity.hpp"
#include "rota/io/schema.hpp"

namespace rota::io {

// {method, units, baseline {OUTPUT: value}, setup_s, wall_time_s, parameters: [{name, value,
// step, seconds, derivatives {OUTPUT: d OUTPUT / d parameter}}]}; OUTPUT the names of
// analysis::FlightOutputs (controls in rad, hub loads N_b/rev nondimensional).
Json sensitivity_json(const analysis::FlightSensitivity& s);

// DIR/sensitivities.csv: one row per parameter: parameter, value, step, then the derivatives.
void write_sensitivity_csv(const std::filesystem::path& dir, const analysis::FlightSensitivity& s);

}  // namespace rota::io
