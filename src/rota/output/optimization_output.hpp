#pragma once
// The outputs of `rota optimize`: a design's report as JSON (its variables, objective, N_b/rev hub
// loads, constraints, frequencies, least damping) and the iteration history as CSV.
#include <filesystem>
#include <string>
#include <vector>

#include "rota/input/schema.hpp"
#include "rota/optimize/design_evaluation.hpp"
#include "rota/optimize/problem.hpp"

namespace rota::output {

// {design: {name: value}, objective, feasible, hub_loads: {Fx: A, ...} (the first condition's),
//  conditions: [{advance_ratio, weight, measure, hub_loads, controls_deg, least_damped}],
//  constraints: [{name, value, limit, g, satisfied}], frequencies: [{mode, label, per_rev, mac}],
//  hover_least_damped_real}; a failed analysis: {design, ok: false, failure}.
input::Json design_report_json(const optimize::DesignReport& r, const std::vector<optimize::DesignVariable>& variables);

// [{iteration, design: {name: value}, objective, max_constraint, step, evaluations, failed, accepted, note}]
input::Json history_json(const std::vector<optimize::Iteration>& history,
                  const std::vector<optimize::DesignVariable>& variables);

// iteration,evaluations,objective,max_constraint,step,failed,accepted,<variable names>
void write_history_csv(const std::filesystem::path& path, const std::vector<optimize::Iteration>& history,
                       const std::vector<optimize::DesignVariable>& variables);

}  // namespace rota::output
