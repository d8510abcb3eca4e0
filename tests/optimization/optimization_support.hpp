#pragma once
// Shared by the optimization tests: a case of examples/optimization read into its design problem
// and evaluator, as `rota optimize` builds them.
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/design_case.hpp"
#include "rota/input/optimization_case.hpp"
#include "rota/optimize/design_evaluation.hpp"

namespace rota::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("missing " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string optimization_case(const std::string& name) {
  return std::string(ROTA_EXAMPLES) + "/optimization/" + name;
}

// The design problem of the case text (`file` names it in messages).
inline input::OptimizationSpec optimization_spec(const std::string& text, const std::string& file) {
  const input::Case c = input::parse_case(text, file);
  return input::read_optimization(c, text, input::required_blade(c));
}

inline std::unique_ptr<optimize::DesignEvaluator> design_evaluator(const std::string& text, const std::string& file,
                                                                   int threads = 1) {
  input::OptimizationSpec s = optimization_spec(text, file);
  optimize::DesignBuilder b = input::design_builder(text, file, s.problem.variables);
  return std::make_unique<optimize::DesignEvaluator>(std::move(s.problem), std::move(b), threads);
}

}  // namespace rota::test
