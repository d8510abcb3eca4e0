#include "rota/input/design_case.hpp"

#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"

namespace rota::input {

optimize::DesignBuilder design_builder(const std::string& case_text, const std::string& file,
                                       const std::vector<optimize::DesignVariable>& variables) {
  std::vector<std::string> paths;
  for (const optimize::DesignVariable& v : variables) paths.push_back(v.path);
  return [case_text, file, paths](const Eigen::VectorXd& x) {
    std::string text = case_text;
    for (std::size_t i = 0; i < paths.size(); ++i) text = with_parameter(text, file, paths[i], x(Eigen::Index(i)));
    const Case c = parse_case(text, file);
    const BladeSpec spec = required_blade(c);
    if (!spec.flight.flight) throw InputError(SourceLocation{file, 0, 0}, "the case has no `flight`");
    return flight::DesignPoint{aeroelastic_case(c, spec), *spec.flight.flight};
  };
}

}  // namespace rota::input
