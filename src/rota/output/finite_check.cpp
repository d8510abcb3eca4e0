// Finding a non-finite number in a result document.
#include "rota/output/finite_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace rota::output {
namespace {

std::optional<NonFinite> search(const input::Json& j, const std::string& path) {
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (!std::isfinite(x)) return NonFinite{path.empty() ? "(the document)" : path, fmt::format("{}", x)};
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (auto found = search(value, path.empty() ? key : path + "." + key)) return found;
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (auto found = search(j[i], fmt::format("{}[{}]", path, i))) return found;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<NonFinite> first_non_finite(const input::Json& doc, const std::string& prefix) {
  return search(doc, prefix);
}

void require_finite(const input::Json& doc, const std::string& prefix) {
  if (const auto bad = first_non_finite(doc, prefix)) {
    throw std::runtime_error(fmt::format("the result has a non-finite number ({}) at {}: nothing is printed or "
                                         "written (a number of the case beyond what double precision holds?)",
                                         bad->value, bad->path));
  }
}

}  // namespace rota::output
