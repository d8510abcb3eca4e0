#pragma once
// The aerodynamic keys of a case file: `aero` (the airfoil and the air), `hover` (the condition of
// `rota hover`) and `stability` (the eigenproblem). Read and checked with the blade (every
// problem an InputError at its node); the chord and air density that the literature gives as a
// solidity and a Lock number are resolved once the blade's mass is known.
#include <optional>

#include "rota/aero/airfoil.hpp"
#include "rota/beam/blade_input.hpp"
#include "rota/hover/aeroelastic_stability.hpp"
#include "rota/hover/hover_equilibrium.hpp"
#include "rota/input/schema.hpp"

namespace rota::input {

struct AeroSpec {
  aero::AeroInput aero;  // enabled; semichord and air_density set when given directly
  std::optional<double> solidity, chord_over_radius, lock_number;  // resolved against the rotor and the blade
  SourceLocation where;
  SourceLocation chord_where;  // of the key that gives the chord (chord, solidity or chord_over_radius)
  std::string chord_key;
};

// The largest chord a rotor blade can have: half the radius (real blades have c/R of 0.03-0.1;
// a larger one is a typing error, e.g. millimetres in an SI case).
inline constexpr double kMaxChordOverRadius = 0.5;

struct AeroSpecs {
  std::optional<AeroSpec> aero;
  hover::HoverOptions hover;
  hover::StabilityOptions stability;
};

// `root` is the case map; `collective_deg` the rotor's (the hover default).
AeroSpecs read_aero_specs(const Fields& root, const std::string& file, double collective_deg);

// The case's aerodynamics resolved on its structure: the chord from the solidity, the air density
// from the Lock number (with the flap inertia of the structural model). Enables the airloads.
void enable_aero(beam::StructuralCase& c, const AeroSpec& spec);

}  // namespace rota::input
