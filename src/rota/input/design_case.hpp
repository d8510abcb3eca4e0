#pragma once
// The designs of a case: the case text with the design variables' numbers set (input/case_edit.hpp)
// and read again whole, so that everything derived from them follows (a section's stiffness, the
// tip geometry, the Lock number's air density).
#include <string>
#include <vector>

#include "rota/optimize/blade_design.hpp"

namespace rota::input {

// The design at x: the blade with its aerodynamics and the case's flight. Throws InputError when
// the edited case is not valid (e.g. a number out of its range).
optimize::DesignBuilder design_builder(const std::string& case_text, const std::string& file,
                                       const std::vector<optimize::DesignVariable>& variables);

}  // namespace rota::input
