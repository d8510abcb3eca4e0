#pragma once
// Machine-readable outputs of `rota hover`: the JSON result and the CSV tables
// (file formats: docs/user-guide.md).
#include <filesystem>

#include "rota/hover/hover_analysis.hpp"
#include "rota/input/schema.hpp"

namespace rota::output {

// {collective_deg, thrust_coefficient, ct_over_sigma, torque_coefficient, inflow, rotor {solidity,
// lock_number, chord_over_radius, flap_inertia}, tip, stations, iterations, residual_norm,
// method, basis, solver, complete_below_per_rev (Arnoldi), solver_fallback (when Arnoldi gave
// way to the dense solve), stable, eigenvalues: [{index, label, real_per_rev, imag_per_rev,
// damping_ratio, frequency_hz, participation}]}.
input::Json hover_result_json(const hover::HoverAnalysis& h);

// DIR/deflections.csv (as `rota static`) and DIR/eigenvalues.csv: index, label, real_per_rev,
// imag_per_rev, damping_ratio, frequency_hz, flap, lag, torsion, axial.
void write_hover_csvs(const std::filesystem::path& dir, const hover::HoverAnalysis& h);

}  // namespace rota::output
