// `rota schema` and `rota check`: the reference of the case file, and one file validated.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cmd_common.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/json_text.hpp"
#include "rota/input/optimization_case.hpp"
#include "rota/input/resolved_case.hpp"
#include "rota/input/schema.hpp"
#include "rota/output/finite_check.hpp"

namespace rota::app {

int run_schema() {
  std::cout << input::schema_markdown();
  return 0;
}

int run_check(const std::string& case_file) {
  const input::Case c = input::load_case(case_file);
  const input::Json resolved = input::resolved_case_json(c);
  output::require_finite(resolved);  // derived constants of extreme numbers
  std::cout << input::json_text(resolved) << "\n";
  std::string blade;
  if (c.has_blade()) {
    const input::BladeSpec b = input::required_blade(c);
    blade = b.uniform ? ", a uniform blade" : fmt::format(", a blade of {} station{}", b.stations.size(), b.stations.size() == 1 ? "" : "s");
    if (c.root["optimization"].IsDefined()) {
      const input::OptimizationSpec o = input::read_optimization(c, read_file(case_file), b);
      blade += fmt::format(", an optimization of {} variables and {} constraints", o.problem.variables.size(),
                           o.problem.constraints.frequencies.size() + (o.problem.constraints.floquet ? 1 : 0) +
                               (o.problem.constraints.hover ? 1 : 0));
    }
  }
  spdlog::info("{}: valid ({} materials, {} sections{})", case_file, c.materials.size(), c.sections.size(), blade);
  return 0;
}

}  // namespace rota::app
