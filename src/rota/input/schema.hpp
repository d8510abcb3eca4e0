#pragma once
// The case-file schema, declared once: for every kind of object in a case file, the table of its
// fields (key, type, required or default, constraint, description). The parser reads every map
// through `Fields`, so unknown keys, missing keys, wrong types and constraint violations are all
// detected here; `schema_markdown()` turns the same tables into docs/case-reference.md.
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rota/core/error.hpp"

namespace rota::input {

// A viscous structural damping above critical (1) is no structural damping: a typo for a
// percentage (stability.structural_damping, solution.structural_damping).
inline constexpr double kMaxStructuralDamping = 1.0;

using Json = nlohmann::ordered_json;  // keeps keys in file / schema order

enum class FieldType { number, integer, string, boolean, list, map, vec2 };

// What a present value must satisfy beyond its type. Numbers must always be finite.
enum class Constraint {
  none,
  positive,      // > 0
  non_negative,  // >= 0
  at_least_one,  // integer >= 1
  poisson,       // isotropic Poisson ratio: -1 < nu < 0.5
  one_of,        // value (scalars) or item count (lists) is one of `choices`
  non_empty,     // string or list with at least one item / map with at least one entry
};

struct Field {
  std::string key;
  FieldType type = FieldType::number;
  bool required = false;
  Json default_value;                // used when the key is absent (null: no fixed default)
  std::string default_note;          // a default that depends on other fields, e.g. "= E2"
  Constraint constraint = Constraint::none;
  std::vector<std::string> choices;  // for Constraint::one_of
  FieldType item = FieldType::map;   // type of list items / map values
  Constraint item_constraint = Constraint::none;
  std::string item_kind;             // list items / map values that are objects: their kind
  std::vector<std::string> words;    // keywords accepted instead of a value of `type`
  // A second accepted type (e.g. a map or a list): a value of this shape is accepted as given
  // (its content is checked by the reader); `or_kind` describes it on the reference page.
  std::optional<FieldType> or_type;
  std::string or_kind;
  std::string description;           // one line, with units: [F] force, [L] length, [M] mass
};

struct ObjectSchema {
  std::string kind;  // e.g. "ply"
  std::string description;
  std::vector<Field> fields;
  std::string rules;  // rules that involve several fields, for the reference page
  const Field* find(std::string_view key) const;
};

// Every object kind of the case file, in reference-page order.
const std::vector<ObjectSchema>& schemas();
// The schema of one kind; throws std::logic_error for a kind that is not declared.
const ObjectSchema& schema(std::string_view kind);
// The Markdown reference of the case file (docs/case-reference.md).
std::string schema_markdown();

// Where a YAML node is, 1-based (0 when yaml-cpp does not know).
SourceLocation location(const YAML::Node& node, const std::string& file);
// A scalar written as a string however it looks: quoted ("383") or tagged !!str (!!str 383). It
// is never read as a number, a keyword or a boolean.
bool is_string_scalar(const YAML::Node& node);
// "a number", "a list", "null (an empty value)", ... : what a node is, for error messages.
std::string describe_node(const YAML::Node& node);
// One scalar checked with the rules of a `number` field (finite, plain, not quoted) and the
// constraint; throws InputError "PATH: ..." at the node otherwise.
double checked_number(const YAML::Node& node, const std::string& path, const std::string& file,
                      Constraint constraint = Constraint::none);

// One YAML map read through the schema of its kind. The constructor validates the whole map;
// the accessors return the value, or the schema default when the key is absent.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string_view kind, std::string path, std::string file);

  bool has(std::string_view key) const;
  double number(std::string_view key) const;
  int integer(std::string_view key) const;
  std::string string(std::string_view key) const;
  bool boolean(std::string_view key) const;
  Eigen::Vector2d vec2(std::string_view key) const;
  std::vector<Eigen::Vector2d> vec2_list(std::string_view key) const;
  std::vector<int> integer_list(std::string_view key) const;
  // A list of numbers (the schema default when absent).
  std::vector<double> number_list(std::string_view key) const;
  // For a field that accepts keywords: the keyword given (or the default, when absent), or
  // nothing when a value of the field's type is given.
  std::optional<std::string> word(std::string_view key) const;
  // A list or map value (an empty sequence when absent).
  YAML::Node node(std::string_view key) const;

  const YAML::Node& map() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  std::string path(std::string_view key) const;      // "materials.as4.E2"
  SourceLocation where() const;                      // of the map
  SourceLocation where(std::string_view key) const;  // of the value (the map when absent)
  // Throws InputError at the value of `key` (at the map when absent): "PATH.KEY: message".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;  // at the map: "PATH: message"

 private:
  const Field& field(std::string_view key) const;
  void check_value(const Field& f, const YAML::Node& value) const;

  YAML::Node node_;
  const ObjectSchema* schema_;
  std::string path_;
  std::string file_;
};

}  // namespace rota::input
