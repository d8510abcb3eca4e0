#pragma once
// The shipped composite blades (examples/composite_blade_{single,two}_cell.yaml) as the tests and
// the benchmarks use them: cut to `elements` straight elements (+ the tip element when the tip is
// swept), with a BO-105-like aero of chord 0.27 m and Lock number 5.5. Header-only and free of
// GoogleTest, so that bench/*.cpp include it too.
#include <string>

#include "rota/input/blade_case.hpp"

namespace rota::test {

inline beam::StructuralCase example_composite_blade(const std::string& file, int elements, double tip_sweep_deg = 0.0) {
  const input::Case c = input::load_case(std::string(ROTA_SOURCE_DIR) + "/examples/" + file);
  input::BladeSpec spec = input::required_blade(c);
  spec.blade.elements = elements;
  if (tip_sweep_deg != 0.0) spec.blade.tip.sweep_deg = tip_sweep_deg;
  beam::StructuralCase s = input::structural_case(c, spec);
  input::AeroSpec a;
  a.aero.enabled = true;
  a.aero.airfoil.semichord = 0.135;
  a.lock_number = 5.5;
  input::enable_aero(s, a);
  return s;
}

}  // namespace rota::test
