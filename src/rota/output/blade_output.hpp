#pragma once
// Machine-readable outputs of the blade analyses (static equilibrium, free vibration, fan
// diagram): the JSON results and the CSV tables (file formats: docs/user-guide.md).
#include <filesystem>
#include <string>

#include "rota/input/schema.hpp"
#include "rota/structure/fan_diagram.hpp"
#include "rota/structure/free_vibration.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::output {

// {"system", "force", "length", "mass", "angle": "rad", "frequency": "Hz", "speed": "rpm"}.
input::Json blade_units_json(const std::string& units);

// {u1, u2, u3, twist, slope_flap, slope_lag}; with `position` first r, s and tip_part too.
input::Json deflection_json(const beam::NodeDeflection& d, bool position);

// {residual, floor, tolerance, iterations, accepted_by: "tolerance" | "floor"}: how an iterative
// solution was accepted (residual and floor in the units of the tolerance).
input::Json convergence_json(const numerics::Convergence& c);

// {tip, stations, iterations, residual_norm, residual_history, load_steps, convergence}.
input::Json static_result_json(const structure::StaticResult& r);
// {tip, iterations, residual_norm, load_steps, convergence}: the equilibrium the modes are about.
input::Json equilibrium_summary_json(const structure::StaticResult& r);
// {equilibrium, modes: [{index, label, frequency_hz, frequency_per_rev, participation: {flap,
// lag, torsion, axial}, shape: {r: [...], s, flap, lag, torsion, axial}}]}.
input::Json modes_result_json(const structure::ModesResult& r);
// {rpm: [...], branches: [{label, frequency_hz: [...], mac: [...]}]}.
input::Json fan_result_json(const structure::FanResult& r);

// DIR/deflections.csv: node, r, s, tip_part, u1, u2, u3, twist, slope_flap, slope_lag.
void write_static_csvs(const std::filesystem::path& dir, const structure::StaticResult& r);
// DIR/modes.csv: index, label, frequency_hz, frequency_per_rev, flap, lag, torsion, axial
// (participations); DIR/mode_shapes.csv: mode, label, node, r, s, flap, lag, torsion, axial.
void write_modes_csvs(const std::filesystem::path& dir, const structure::ModesResult& r);
// DIR/fan.csv, one row per branch and speed: branch, label, rpm, frequency_hz, frequency_per_rev, mac.
void write_fan_csv(const std::filesystem::path& dir, const structure::FanResult& r);

}  // namespace rota::output
