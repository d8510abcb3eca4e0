#pragma once
// The rotor, blade, loads and modes of a case file. read_blade() reads and checks them (every
// problem is an InputError located at the offending node, like the rest of the case file);
// structural_case() then analyses the sections the stations name and tunes a `uniform` blade,
// giving the structural model's input (beam/blade_input.hpp).
#include <optional>
#include <string>
#include <vector>

#include "rota/beam/blade_input.hpp"
#include "rota/core/keyed_cache.hpp"
#include "rota/input/aero_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/flight_case.hpp"
#include "rota/structure/free_vibration.hpp"
#include "rota/structure/uniform_blade.hpp"

namespace rota::input {

// One station as given in the case file (before any section is analysed).
struct StationSpec {
  enum class Form { section, properties, matrices };
  double r = 0.0;
  Form form = Form::properties;
  std::string section;                     // Form::section: the name of a section of the case
  beam::EngineeringProperties properties;  // Form::properties, every default filled in
  beam::Matrix6 stiffness = beam::Matrix6::Zero();    // Form::matrices (symmetrized)
  beam::Matrix6 mass_matrix = beam::Matrix6::Zero();  // Form::matrices (symmetrized)
  SourceLocation where;
};

// The rotor/blade part of a case, validated, every default filled in.
struct BladeSpec {
  beam::RotorInput rotor;
  beam::BladeInput blade;            // everything but blade.stations (see `stations`, `uniform`)
  std::vector<StationSpec> stations;  // empty for a `uniform` blade
  std::optional<structure::UniformTarget> uniform;
  beam::LoadInput loads;
  structure::ModesOptions modes;      // `modes:` of the case
  AeroSpecs aero;                    // `aero`, `hover`, `stability` of the case
  FlightSpecs flight;                // `flight`, `solution` of the case
};

// Default polar mass radius of gyration of a `uniform` blade, as a fraction of the radius
// (Hodges and Ormiston, NASA TN D-8192, 1976: k_m / R = 0.025).
constexpr double kDefaultRadiusOfGyration = 0.025;
// Limits that keep the (dense) structural matrices of a run within reason.
constexpr int kMaxBladeElements = 500, kMaxTipElements = 100, kMaxModes = 200, kMaxBlades = 64;

// The blade of the case, or nothing when the case has no `blade`. parse_case() calls it, so a
// loaded Case has a valid blade part; throws InputError otherwise.
std::optional<BladeSpec> read_blade(const Case& c);

// The blade of the case; throws InputError (at the top of the file) when the case has none.
BladeSpec required_blade(const Case& c);

// The structural model's input: the stations' sections analysed (each named section once, its
// properties moved to its shear centre), engineering properties and matrices converted, a
// `uniform` blade tuned (structure::tune_uniform_blade). Throws InputError (at the top of the file)
// when the case has no blade, and ConvergenceError when a uniform blade cannot be tuned.
// A uniform blade's tuning is kept by every number it reads (the rotor, the blade but its stations,
// the loads, the targets): a sweep or an optimization step that changes none of them (a
// collective, an advance ratio) does not tune it again. At most kTunedBladeCacheSize entries.
beam::StructuralCase structural_case(const Case& c);
beam::StructuralCase structural_case(const Case& c, const BladeSpec& spec);
constexpr std::size_t kTunedBladeCacheSize = 16;
CacheStats tuned_blade_cache_stats();
void clear_tuned_blade_cache();
// The structural case with the airloads enabled; InputError (at the top of the file) when the
// case has no `aero`, and at rotor.rpm when the rotor does not turn (rpm 0).
beam::StructuralCase aeroelastic_case(const Case& c, const BladeSpec& spec);

}  // namespace rota::input
