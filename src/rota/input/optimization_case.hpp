#pragma once
// The `optimization` key of a case file (rota optimize): design variables, objective, conditions,
// constraints and the optimizer, read into the blade-design problem; every problem an InputError
// at its node.
#include <string>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/optimize/blade_design.hpp"

namespace rota::input {

struct OptimizationSpec {
  optimize::BladeDesignProblem problem;  // settings from the case's modes, solution, hover, stability
  std::vector<SourceLocation> variable_paths;  // where each variable's `path` is
  std::vector<SourceLocation> frequency_modes;  // where each frequency constraint's `mode` is
};

// `text` is the case file's text (the variables' initial values are read from it); InputError
// when the case has no `optimization` or no `flight`, or anything in it is wrong.
OptimizationSpec read_optimization(const Case& c, const std::string& text, const BladeSpec& spec);

}  // namespace rota::input
