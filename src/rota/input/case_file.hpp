#pragma once
// Reading a case file (YAML) into validated section specifications and materials, and checking
// its rotor and blade (input/blade_case.hpp turns those into the structural model's input).
// Every problem with the file throws rota::InputError located at the offending node.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/input/reference.hpp"
#include "rota/section/section_spec.hpp"

namespace rota::input {

// A material as resolved from the file (every default filled in), for `rota check`.
struct MaterialInput {
  std::string name;
  std::string kind;  // "isotropic" or "orthotropic"
  std::vector<std::pair<std::string, double>> constants;  // in schema order, e.g. {"E", 7e10}
  SourceLocation where;
};

struct Case {
  std::string file;   // the path it was read from, as given
  int version = 1;    // `rota:` schema version
  std::string units;  // "SI" or "US"
  std::string title;
  std::vector<MaterialInput> material_inputs;  // file order
  section::MaterialTable materials;
  std::vector<section::SectionSpec> sections;  // file order
  std::map<std::string, Reference> references;  // by section name, every section
  // The parsed document: the rotor, blade, loads and modes keys are read from it by
  // input/blade_case.hpp (validated by load_case / parse_case already).
  YAML::Node root;
  bool has_blade() const { return root.IsMap() && root["blade"].IsDefined(); }

  // The section called `name`, or nullptr.
  const section::SectionSpec* find_section(const std::string& name) const;
  // The `reference` of the section called `name` (the default for an unknown name).
  Reference reference(const std::string& name) const;
};

// Reads and validates the case file at `path`.
Case load_case(const std::string& path);
// Parses case-file text; `file` names it in error locations.
Case parse_case(const std::string& text, const std::string& file);

}  // namespace rota::input
