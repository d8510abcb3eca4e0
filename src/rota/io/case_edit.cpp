#include "rota/io/case_edit.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/io/case_file.hpp"
#include "rota/io/schema.hpp"

namespace rota::io {
namespace {

constexpr const char* kForm = "a path is KEY.KEY..., with list items by index from 0 or by name, e.g. rotor.rpm";

// Where the walk through the document is: the node reached and the path that led there.
struct Walk {
  YAML::Node node;
  std::string prefix;  // "" at the top of the document
  std::string file;
  std::string path;    // the whole path asked for

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(location(node, file), path + ": " + message);
  }
  std::string here() const { return prefix.empty() ? "the case file" : "`" + prefix + "`"; }
};

std::vector<std::string> split(const Walk& w) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = w.path.find('.', start)) != std::string::npos; start = dot + 1) {
    parts.push_back(w.path.substr(start, dot - start));
  }
  parts.push_back(w.path.substr(start));
  for (const std::string& p : parts) {
    if (p.empty()) w.fail(std::string("empty part in the path; ") + kForm);
  }
  return parts;
}

YAML::Node load(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0},
                     "YAML syntax error: " + e.msg);
  }
}

std::string key_list(const YAML::Node& map) {
  std::string out;
  for (const auto& entry : map) {
    out += (out.empty() ? "" : ", ") + (entry.first.IsScalar() ? entry.first.Scalar() : std::string("?"));
  }
  return out;
}

YAML::Node map_child(const Walk& w, const std::string& key) {
  const YAML::Node& map = w.node;  // const: looking a key up must never insert it
  const YAML::Node child = map[key];
  if (!child.IsDefined()) {
    w.fail(fmt::format("{} has no key `{}` (its keys: {}); a key left out of the file takes its default, and "
                       "must be written in the file to be swept",
                       w.here(), key, key_list(map)));
  }
  return child;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

YAML::Node list_item(const Walk& w, const std::string& part) {
  const std::size_t size = w.node.size();
  if (is_index(part)) {
    const std::size_t index = std::stoul(part);
    if (index >= size) w.fail(fmt::format("{} is a list of {} items, numbered from 0", w.here(), size));
    return w.node[index];
  }
  // lists of named maps: the item whose `name` is `part`
  std::vector<YAML::Node> named;
  for (const YAML::Node& item : w.node) {
    if (item.IsMap() && item["name"].IsScalar() && item["name"].Scalar() == part) named.push_back(item);
  }
  if (named.size() == 1) return named.front();
  if (named.empty()) {
    w.fail(fmt::format("{} is a list of {} items: select one by its index, 0 to {}, or by its `name`; no item is "
                       "named `{}`",
                       w.here(), size, size == 0 ? 0 : size - 1, part));
  }
  w.fail(fmt::format("{} has {} items named `{}`; select one by its index", w.here(), named.size(), part));
}

// A number as the case file writes one: a plain (unquoted) finite decimal scalar.
bool is_number(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return false;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(x);
}

// The node of the number at `path`, found in `root`.
YAML::Node find_number(const YAML::Node& root, const std::string& file, const std::string& path) {
  Walk w{root, "", file, path};
  for (const std::string& part : split(w)) {
    if (!w.node.IsMap() && !w.node.IsSequence()) {
      w.fail(fmt::format("{} is {}, it has no `{}`", w.here(), describe_node(w.node), part));
    }
    const YAML::Node next = w.node.IsMap() ? map_child(w, part) : list_item(w, part);
    w.prefix += (w.prefix.empty() ? "" : ".") + part;
    w.node.reset(next);  // not `=`: assigning a yaml-cpp node overwrites the node it refers to
  }
  if (!is_number(w.node)) w.fail(fmt::format("is {}, not a number; a swept parameter must be a number", describe_node(w.node)));
  return w.node;
}

// Shortest text that reads back as exactly `value` ("425", "0.1", "1e-05"), a valid case-file number.
std::string written(double value) { return fmt::format("{}", value); }

std::string replaced(const std::string& text, const YAML::Node& root, YAML::Node number, double value) {
  const YAML::Mark mark = number.Mark();
  const std::string& old = number.Scalar();
  if (mark.pos >= 0 && text.compare(std::size_t(mark.pos), old.size(), old) == 0) {
    return text.substr(0, std::size_t(mark.pos)) + written(value) + text.substr(std::size_t(mark.pos) + old.size());
  }
  // The number's text is not where yaml-cpp marks it (behind an anchor, say): write the whole
  // document anew instead. Comments and layout are lost, the content is the same.
  number = written(value);
  return YAML::Dump(root) + "\n";
}

}  // namespace

double parameter_value(const std::string& case_text, const std::string& file, const std::string& path) {
  const YAML::Node root = load(case_text, file);
  return std::strtod(find_number(root, file, path).Scalar().c_str(), nullptr);
}

std::string with_parameter(const std::string& case_text, const std::string& file, const std::string& path,
                           double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("with_parameter: the value must be finite");
  const YAML::Node root = load(case_text, file);
  std::string text = replaced(case_text, root, find_number(root, file, path), value);
  parse_case(text, file);  // the edited case is checked whole, as if read from the file
  return text;
}

}  // namespace rota::io
