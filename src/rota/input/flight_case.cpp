#include "rota/input/flight_case.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rota::input {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Sizes of the forward-flight solution, checked before anything is allocated: each azimuth of the
// balance holds the blade's evaluation there, each Floquet sample a dense system matrix, and each
// RK4 step of the monodromy one or two linearizations of the blade.
constexpr int kMaxAzimuths = 10000, kMaxFloquetSamples = 10000, kMaxFloquetSteps = 100000;

void read_offset(const Fields& f, double& x, double& z) {
  x = f.number("x");
  z = f.number("z");
}

}  // namespace

flight::FlightCondition read_flight_condition(const Fields& f) {
  flight::FlightCondition fc;
  fc.advance_ratio = f.number("advance_ratio");
  if (fc.advance_ratio > 1.0)
    f.fail("advance_ratio", fmt::format("is {:g}; the strip theory has no compressibility and the trim "
                                        "no model of a slowed rotor: at most 1", fc.advance_ratio));
  flight::Helicopter& h = fc.helicopter;
  h.weight_coefficient = f.number("weight_coefficient");
  h.flat_plate_area_ratio = f.number("flat_plate_area_ratio");
  read_offset(Fields(f.node("cg"), "flight offset", f.path("cg"), f.file()), h.x_cg, h.z_cg);
  read_offset(Fields(f.node("drag_centre"), "flight offset", f.path("drag_centre"), f.file()), h.x_drag, h.z_drag);
  if (f.word("trim")) {
    fc.trim = flight::TrimKind::propulsive;
    return fc;
  }
  const YAML::Node t = f.node("trim");
  if (!t.IsMap() || t.size() != 1)
    f.fail("trim", "expected `propulsive`, `{wind_tunnel: {...}}` or `{controls: {...}}`");
  const std::string kind = t.begin()->first.as<std::string>();
  const std::string path = f.path("trim") + "." + kind;
  if (kind == "wind_tunnel") {
    const Fields w(t.begin()->second, "wind tunnel trim", path, f.file());
    fc.trim = flight::TrimKind::wind_tunnel;
    fc.shaft_angle = w.number("shaft_deg") * kDeg;
    fc.ct_over_sigma = w.number("ct_over_sigma");
  } else if (kind == "controls") {
    const Fields w(t.begin()->second, "given controls", path, f.file());
    fc.trim = flight::TrimKind::controls;
    fc.shaft_angle = w.number("shaft_deg") * kDeg;
    fc.given.collective = w.number("collective_deg") * kDeg;
    fc.given.cyclic_cos = w.number("cyclic_cos_deg") * kDeg;
    fc.given.cyclic_sin = w.number("cyclic_sin_deg") * kDeg;
    if (!(std::abs(fc.given.collective) < 60 * kDeg))
      w.fail("collective_deg", "expected less than 60 in size");
  } else {
    throw InputError(location(t.begin()->first, f.file()),
                     fmt::format("{}: unknown trim `{}`; expected `wind_tunnel` or `controls` (or the word `propulsive`)",
                                 f.path("trim"), kind));
  }
  return fc;
}

FlightSpecs read_flight_specs(const Fields& root, const std::string& file, bool has_aero, int blades) {
  FlightSpecs s;
  if (root.has("flight")) {
    if (!has_aero) root.fail("flight", "needs the blade's `aero` (chord, air density, airfoil)");
    s.flight = read_flight_condition(Fields(root.node("flight"), "flight", "flight", file));
  }
  const Fields f(root.node("solution"), "solution", "solution", file);
  flight::ForwardFlightOptions& o = s.solution;
  o.basis.modes = f.integer("modes");
  if (o.basis.modes > 60) f.fail("modes", fmt::format("is {}; at most 60 allowed", o.basis.modes));
  o.basis.axial_modes = f.integer("axial_modes");
  if (o.basis.axial_modes > 20) f.fail("axial_modes", fmt::format("is {}; at most 20 allowed", o.basis.axial_modes));
  o.basis.axial_dofs = f.string("axial") == "dofs";
  o.basis.structural_damping = f.number("structural_damping");
  if (o.basis.structural_damping > kMaxStructuralDamping)
    f.fail("structural_damping", fmt::format("is {}; at most {} (critical damping; it is a fraction, not a percentage)",
                                             o.basis.structural_damping, kMaxStructuralDamping));
  o.harmonics = f.integer("harmonics");
  if (o.harmonics > 24) f.fail("harmonics", fmt::format("is {}; at most 24 allowed", o.harmonics));
  o.azimuths = f.integer("azimuths");
  if (o.azimuths != 0 && o.azimuths <= 2 * o.harmonics + 1)
    f.fail("azimuths", fmt::format("is {}; the balance of {} harmonics needs more than {} (or 0: automatic)",
                                   o.azimuths, o.harmonics, 2 * o.harmonics + 1));
  if (o.azimuths > kMaxAzimuths)
    f.fail("azimuths", fmt::format("is {}; at most {} allowed (each azimuth holds the blade's evaluation there; "
                                   "0 chooses a multiple of the blade count >= max(24, 4 N_h + 4))",
                                   o.azimuths, kMaxAzimuths));
  if (o.azimuths != 0 && blades > 0 && o.azimuths % blades != 0)
    f.fail("azimuths", fmt::format("is {}; it must be a multiple of the {} blades (the hub loads sum the blades "
                                   "at equally spaced azimuths), or 0: automatic",
                                   o.azimuths, blades));
  o.max_iterations = f.integer("max_iterations");
  o.continuation = f.boolean("continuation");
  s.floquet_steps = f.integer("floquet_steps");
  if (s.floquet_steps > kMaxFloquetSteps)
    f.fail("floquet_steps", fmt::format("is {}; at most {} RK4 steps per rev allowed (0: automatic)", s.floquet_steps,
                                        kMaxFloquetSteps));
  const std::string integrator = f.string("floquet_integrator");
  s.floquet_integrator = integrator == "rk4"      ? flight::MonodromyIntegrator::rk4
                         : integrator == "magnus" ? flight::MonodromyIntegrator::magnus
                                                  : flight::MonodromyIntegrator::automatic;
  s.floquet_samples = f.integer("floquet_samples");
  if (s.floquet_samples > 0 && s.floquet_samples < 3) f.fail("floquet_samples", "must be 0 or at least 3");
  if (s.floquet_samples > kMaxFloquetSamples)
    f.fail("floquet_samples", fmt::format("is {}; at most {} allowed (each sample holds a dense system matrix; 0 "
                                          "linearizes the blade at every RK4 node instead)",
                                          s.floquet_samples, kMaxFloquetSamples));
  return s;
}

}  // namespace rota::input
