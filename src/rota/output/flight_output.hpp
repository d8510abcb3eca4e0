#pragma once
// Machine-readable outputs of `rota trim` and `rota floquet`: the JSON result and the CSV tables
// (file formats: docs/user-guide.md).
#include <filesystem>
#include <optional>

#include "rota/flight/floquet.hpp"
#include "rota/flight/flight_warnings.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/input/schema.hpp"

namespace rota::output {

// The mean hub loads in trim-coefficient form: by rho pi R^2 (Omega R)^2 and that times R.
flight::Load6 hub_coefficients(const flight::ForwardFlightResult& r);

// {advance_ratio, trim {kind, collective_deg, cyclic_cos_deg, cyclic_sin_deg, shaft_angle_deg,
// inflow}, rigid_start {same}, thrust_coefficient, ct_over_sigma, flapping {cos, sin}, rotor {...},
// basis {modes, labels, frequency_per_rev}, hub_loads {mean, harmonics: [{harmonic, Fx..Mz:
// {cos, sin, amplitude, amplitude_nondimensional}}], force_scale, moment_scale, objective},
// tip_response [{psi_deg, lag, flap, twist}], convergence {...}, floquet [...] when given}.
input::Json flight_result_json(const flight::ForwardFlightResult& r, const flight::FloquetResult* floquet);

// DIR/tip_response.csv, DIR/hub_loads.csv (harmonics), DIR/hub_history.csv (against azimuth),
// DIR/modal_response.csv (Fourier coefficients), and DIR/floquet.csv when given.
void write_flight_csvs(const std::filesystem::path& dir, const flight::ForwardFlightResult& r,
                       const flight::FloquetResult* floquet);

}  // namespace rota::output
