#include "rota/input/case_edit.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/schema.hpp"

namespace rota::input {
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
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// "0 to 4", or "none: the list is empty"
std::string index_range(std::size_t size) {
  return size == 0 ? std::string("none: the list is empty") : fmt::format("0 to {}", size - 1);
}

YAML::Node list_item(const Walk& w, const std::string& part) {
  const std::size_t size = w.node.size();
  if (is_index(part)) {
    // too many digits for any list: out of range without converting
    const std::size_t index = part.size() <= 18 ? std::stoull(part) : std::size_t(-1);
    if (index >= size) {
      w.fail(fmt::format("{} is a list of {} item{}, numbered from 0: index {} is out of range (valid indices: {})",
                         w.here(), size, size == 1 ? "" : "s", part, index_range(size)));
    }
    return w.node[index];
  }
  // lists of named maps: the item whose `name` is `part` (const: looking `name` up never inserts it)
  std::vector<YAML::Node> named;
  for (const YAML::Node& item : w.node) {
    if (!item.IsMap()) continue;
    const YAML::Node name = item["name"];
    if (name.IsDefined() && name.IsScalar() && name.Scalar() == part) named.push_back(item);
  }
  if (named.size() == 1) return named.front();
  if (named.empty()) {
    w.fail(fmt::format("{} is a list of {} item{}: select one by its index ({}) or by its `name`; no item is "
                       "named `{}`",
                       w.here(), size, size == 1 ? "" : "s", index_range(size), part));
  }
  w.fail(fmt::format("{} has {} items named `{}`; select one by its index ({})", w.here(), named.size(), part,
                     index_range(size)));
}

// A number as the case file writes one: a plain (unquoted) finite decimal scalar.
bool is_number(const YAML::Node& n) {
  if (!n.IsScalar() || is_string_scalar(n)) return false;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(x);
}

// The nodes of the numbers at `path`, found in `root`: one, or with `*` parts every item of a list
// (or value of a map) there.
void find_numbers(const Walk& w, const std::vector<std::string>& parts, std::size_t k, std::vector<YAML::Node>& out) {
  if (k == parts.size()) {
    if (!is_number(w.node))
      w.fail(fmt::format("{}is {}, not a number; a swept parameter must be a number",
                         w.prefix == w.path ? "" : w.here() + " ", describe_node(w.node)));
    out.push_back(w.node);
    return;
  }
  const std::string& part = parts[k];
  if (!w.node.IsMap() && !w.node.IsSequence()) {
    w.fail(fmt::format("{} is {}, it has no `{}`", w.here(), describe_node(w.node), part));
  }
  auto descend = [&](const YAML::Node& next, const std::string& name) {
    Walk d{YAML::Node(), w.prefix + (w.prefix.empty() ? "" : ".") + name, w.file, w.path};
    d.node.reset(next);  // not `=`: assigning a yaml-cpp node overwrites the node it refers to
    find_numbers(d, parts, k + 1, out);
  };
  if (part == "*") {
    if (w.node.size() == 0) w.fail(fmt::format("{} is empty: `*` matches nothing", w.here()));
    std::size_t i = 0;
    for (const auto& item : w.node) {
      if (w.node.IsMap()) descend(item.second, item.first.Scalar());
      else descend(item, std::to_string(i));
      ++i;
    }
    return;
  }
  descend(w.node.IsMap() ? map_child(w, part) : list_item(w, part), part);
}

// One term of a parameter: a path and its sign ("-path": set to minus the value).
struct Term {
  std::string path;
  double sign = 1.0;
};

std::vector<Term> terms(const std::string& spec, const std::string& file, const YAML::Node& root) {
  std::vector<Term> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = spec.find(',', start);
    std::string t = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    Term term;
    if (!t.empty() && t[0] == '-') term.sign = -1.0, t.erase(0, 1);
    if (t.empty()) Walk{root, "", file, spec}.fail(std::string("empty term in the parameter; ") + kForm);
    term.path = t;
    out.push_back(term);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// Every number a parameter sets, with the sign of its term.
std::vector<std::pair<YAML::Node, double>> find_parameter(const YAML::Node& root, const std::string& file,
                                                          const std::string& spec) {
  std::vector<std::pair<YAML::Node, double>> out;
  std::vector<std::string> term_of;  // the term that found each number
  try {
    for (const Term& t : terms(spec, file, root)) {
      Walk w{root, "", file, t.path};
      std::vector<YAML::Node> nodes;
      find_numbers(w, split(w), 0, nodes);
      for (YAML::Node& n : nodes) {
        // a number named twice would be set twice: refused before anything is solved
        for (std::size_t k = 0; k < out.size(); ++k) {
          if (n.Mark().pos >= 0 && out[k].first.Mark().pos == n.Mark().pos)
            throw InputError(location(n, file), fmt::format("{}: the terms `{}` and `{}` of the parameter name the "
                                                            "same number; name each number once",
                                                            spec, term_of[k], t.path));
        }
        out.emplace_back(n, t.sign);
        term_of.push_back(t.path);
      }
    }
  } catch (const YAML::Exception& e) {
    // the walk checks every node before it uses it; should the YAML reader still refuse, say where
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 1, e.mark.column >= 0 ? e.mark.column + 1 : 1},
                     spec + ": cannot follow this path through the case file (" + e.msg + ")");
  }
  return out;
}

// Shortest text that reads back as exactly `value` ("425", "0.1", "1e-05"), a valid case-file number.
std::string written(double value) { return fmt::format("{}", value); }

std::string replaced(const std::string& text, const YAML::Node& root,
                     std::vector<std::pair<YAML::Node, double>> numbers, double value) {
  // from the last number in the file to the first, so that the positions still to come stay
  // valid (an order of indices: sorting the nodes themselves would assign yaml-cpp nodes, which
  // overwrites what they refer to)
  std::vector<std::size_t> order(numbers.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto pos = [&](std::size_t i) { return numbers[i].first.Mark().pos; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pos(a) > pos(b); });
  std::string out = text;
  bool in_place = true;
  for (std::size_t k = 0; k < order.size() && in_place; ++k) {
    const auto& [node, sign] = numbers[order[k]];
    const int at = node.Mark().pos;
    in_place = at >= 0 && text.compare(std::size_t(at), node.Scalar().size(), node.Scalar()) == 0;
    if (in_place) out = out.substr(0, std::size_t(at)) + written(sign * value) + out.substr(std::size_t(at) + node.Scalar().size());
  }
  if (in_place) return out;
  // A number's text is not where yaml-cpp marks it (behind an anchor, say): write the whole
  // document anew instead. Comments and layout are lost, the content is the same.
  for (auto& [node, sign] : numbers) node = written(sign * value);
  return YAML::Dump(root) + "\n";
}

}  // namespace

double parameter_value(const std::string& case_text, const std::string& file, const std::string& path) {
  const YAML::Node root = load(case_text, file);
  const auto numbers = find_parameter(root, file, path);
  return numbers.front().second * std::strtod(numbers.front().first.Scalar().c_str(), nullptr);
}

std::string with_parameter(const std::string& case_text, const std::string& file, const std::string& path,
                           double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("with_parameter: the value must be finite");
  const YAML::Node root = load(case_text, file);
  std::string text = replaced(case_text, root, find_parameter(root, file, path), value);
  parse_case(text, file);  // the edited case is checked whole, as if read from the file
  return text;
}

}  // namespace rota::input
