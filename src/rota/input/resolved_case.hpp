#pragma once
// The fully resolved case (every default filled in, plies expanded, the rotor and blade too), as
// printed by `rota check`.
#include "rota/input/case_file.hpp"
#include "rota/input/schema.hpp"

namespace rota::input {

// Keys in file / schema order. Plies appear once per physical ply (`repeat` expanded).
Json resolved_case_json(const Case& c);

}  // namespace rota::input
