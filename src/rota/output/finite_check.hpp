#pragma once
// No result with a NaN or an infinity is printed or written: the JSON writer would turn it into
// null and a table into -nan, and the run would look like a success.
#include <optional>
#include <string>

#include "rota/input/schema.hpp"  // input::Json

namespace rota::output {

// The key path of the first number of `doc` that is not finite, e.g. "sections.cus15.stiffness[0][3]"
// (after `prefix`), with its value, e.g. "nan"; nothing when every number is finite.
struct NonFinite {
  std::string path, value;
};
std::optional<NonFinite> first_non_finite(const input::Json& doc, const std::string& prefix = "");

// Throws std::runtime_error naming the path of the first non-finite number of `doc`.
void require_finite(const input::Json& doc, const std::string& prefix = "");

}  // namespace rota::output
