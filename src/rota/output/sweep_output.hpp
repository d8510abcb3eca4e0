#pragma once
// Machine-readable outputs of a parameter sweep (`rota sweep`): the JSON result and sweep.csv
// (formats: docs/user-guide.md, `rota sweep`).
#include <filesystem>
#include <vector>

#include "rota/input/schema.hpp"
#include "rota/study/sweep.hpp"

namespace rota::output {

// {values: [...], points: [{value, ok, error (failed points only), scalars: {NAME: x, ...}}],
//  branches: [{label, real_per_rev: [...], imag_per_rev, damping_ratio, mac}]}, with null in the
// branches where a point failed or a branch found no match.
input::Json sweep_result_json(const std::vector<study::SweepPoint>& points,
                       const std::vector<study::SweepBranch>& branches);

// DIR/sweep.csv, one row per value: value, ok (1 or 0), the scalars, then per branch
// <label>_real, <label>_imag, <label>_zeta; empty cells where there is no number.
void write_sweep_csv(const std::filesystem::path& dir, const std::vector<study::SweepPoint>& points,
                     const std::vector<study::SweepBranch>& branches);

}  // namespace rota::output
