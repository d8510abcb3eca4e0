#pragma once
// Machine-readable outputs of a parameter sweep (`rota sweep`): the JSON result and sweep.csv
// (formats: docs/user-guide.md, `rota sweep`).
#include <filesystem>
#include <vector>

#include "rota/analysis/sweep.hpp"
#include "rota/io/schema.hpp"

namespace rota::io {

// {values: [...], points: [{value, ok, error (failed points only), scalars: {NAME: x, ...}}],
//  branches: [{label, real_per_rev: [...], imag_per_rev, damping_ratio, mac}]}, with null in the
// branches where a point failed or a branch found no match.
Json sweep_result_json(const std::vector<analysis::SweepPoint>& points,
                       const std::vector<analysis::SweepBranch>& branches);

// DIR/sweep.csv, one row per value: value, ok (1 or 0), the scalars, then per branch
// <label>_real, <label>_imag, <label>_zeta; empty cells where there is no number.
void write_sweep_csv(const std::filesystem::path& dir, const std::vector<analysis::SweepPoint>& points,
                     const std::vector<analysis::SweepBranch>& branches);

}  // namespace rota::io
