#include "rota/input/aero_case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/hover/rotor_parameters.hpp"

namespace rota::input {
namespace {

// Exactly one of two keys that say the same thing in two ways.
void one_of_pair(const Fields& f, const char* a, const char* b) {
  if (f.has(a) && f.has(b)) f.fail(b, fmt::format("cannot be combined with `{}`; give one of them", a));
  if (!f.has(a) && !f.has(b)) f.fail(fmt::format("missing `{}` or `{}`", a, b));
}

AeroSpec read_aero(const Fields& f) {
  AeroSpec s;
  s.where = f.where();
  if (f.has("chord_over_radius") + f.has("chord") + f.has("solidity") != 1)
    f.fail(f.has("chord") ? "chord" : "solidity",
           "give exactly one of `chord`, `solidity` and `chord_over_radius` (the blade's chord, three ways)");
  one_of_pair(f, "air_density", "lock_number");
  aero::AeroInput& a = s.aero;
  a.enabled = true;
  s.chord_key = f.has("chord") ? "chord" : f.has("solidity") ? "solidity" : "chord_over_radius";
  s.chord_where = f.where(s.chord_key);
  if (f.has("chord")) a.airfoil.semichord = 0.5 * f.number("chord");
  if (f.has("solidity")) s.solidity = f.number("solidity");
  if (f.has("chord_over_radius")) s.chord_over_radius = f.number("chord_over_radius");
  if (f.has("air_density")) a.air_density = f.number("air_density");
  if (f.has("lock_number")) s.lock_number = f.number("lock_number");
  a.airfoil.lift_slope = f.number("lift_slope");
  a.airfoil.drag_coefficient = f.number("drag_coefficient");
  a.airfoil.moment_coefficient = f.number("moment_coefficient");
  a.airfoil.ac_offset = f.number("ac_offset");
  const std::string rf = f.string("reverse_flow");
  a.reverse_flow = rf == "circle" ? aero::ReverseFlow::circle : rf == "none" ? aero::ReverseFlow::none : aero::ReverseFlow::pointwise;
  a.apparent_mass = f.boolean("apparent_mass");
  return s;
}

hover::HoverOptions read_hover(const Fields& f, double collective_deg) {
  hover::HoverOptions h;
  int given = 0;
  for (const char* k : {"collective_deg", "ct_over_sigma", "thrust_coefficient"}) {
    if (f.has(k) && given++)
      f.fail(k, "cannot be combined with the other: give one of `collective_deg`, `ct_over_sigma` and "
                "`thrust_coefficient` (the collective is either given or trimmed)");
  }
  if (f.has("ct_over_sigma")) {
    h.ct_over_sigma = f.number("ct_over_sigma");
  } else if (f.has("thrust_coefficient")) {
    h.thrust_coefficient = f.number("thrust_coefficient");
  } else {
    h.collective_deg = f.has("collective_deg") ? f.number("collective_deg") : collective_deg;
    if (!(std::abs(*h.collective_deg) < 60))
      f.fail("collective_deg", fmt::format("is {:g}; expected less than 60 in size", *h.collective_deg));
  }
  const std::string in = f.string("inflow");
  h.inflow = in == "prescribed" ? hover::InflowModel::prescribed
             : in == "linear"   ? hover::InflowModel::linear
                                : hover::InflowModel::momentum;
  if ((in == "prescribed") != f.has("inflow_ratio"))
    f.fail(in == "prescribed" ? "inflow" : "inflow_ratio",
           "`inflow_ratio` goes with `inflow: prescribed`, and only with it");
  if (f.has("inflow_ratio")) h.prescribed_inflow = f.number("inflow_ratio");
  h.max_iterations = f.integer("max_iterations");
  return h;
}

hover::StabilityOptions read_stability(const Fields& f) {
  hover::StabilityOptions s;
  s.method = f.string("method") == "modal" ? hover::StabilityMethod::modal : hover::StabilityMethod::full;
  s.modes = f.integer("modes");
  if (s.modes > 200) f.fail("modes", fmt::format("is {}; at most 200 allowed", s.modes));
  s.axial = f.string("axial") == "substitution" ? hover::AxialTreatment::substitution : hover::AxialTreatment::kept;
  s.axial_modes = f.integer("axial_modes");
  if (s.axial_modes > 20) f.fail("axial_modes", fmt::format("is {}; at most 20 allowed", s.axial_modes));
  s.structural_damping = f.number("structural_damping");
  if (s.structural_damping > kMaxStructuralDamping)
    f.fail("structural_damping", fmt::format("is {}; at most {} (critical damping; it is a fraction, not a percentage)",
                                             s.structural_damping, kMaxStructuralDamping));
  const std::string solver = f.string("solver");
  s.solver = solver == "dense"     ? hover::EigenSolver::dense
             : solver == "arnoldi" ? hover::EigenSolver::arnoldi
                                   : hover::EigenSolver::automatic;
  s.eigenvalues = f.integer("eigenvalues");
  s.max_frequency = f.number("max_frequency");
  if (s.method == hover::StabilityMethod::full) {
    for (const char* k : {"modes", "axial_modes", "structural_damping"})
      if (f.has(k)) f.fail(k, "applies to `method: modal` only");
    if (s.solver == hover::EigenSolver::dense)
      for (const char* k : {"eigenvalues", "max_frequency"})
        if (f.has(k)) f.fail(k, "applies to the Arnoldi solver only (the dense one gives every eigenvalue)");
  } else {
    for (const char* k : {"solver", "eigenvalues", "max_frequency"})
      if (f.has(k)) f.fail(k, "applies to `method: full` only");
  }
  return s;
}

}  // namespace

AeroSpecs read_aero_specs(const Fields& root, const std::string& file, double collective_deg) {
  AeroSpecs s;
  if (root.has("aero")) s.aero = read_aero(Fields(root.node("aero"), "aero", "aero", file));
  for (const char* k : {"hover", "stability"})
    if (root.has(k) && !s.aero) root.fail(k, "needs the blade's `aero` (chord, air density, airfoil)");
  s.hover = read_hover(Fields(root.node("hover"), "hover", "hover", file), collective_deg);
  s.stability = read_stability(Fields(root.node("stability"), "stability", "stability", file));
  return s;
}

void enable_aero(beam::StructuralCase& c, const AeroSpec& spec) {
  c.aero = spec.aero;
  const double R = c.rotor.radius;
  if (spec.solidity) c.aero.airfoil.semichord = 0.5 * *spec.solidity * M_PI * R / c.rotor.blades;
  if (spec.chord_over_radius) c.aero.airfoil.semichord = 0.5 * *spec.chord_over_radius * R;
  const double c_over_R = 2.0 * c.aero.airfoil.semichord / R;
  if (!(c_over_R <= kMaxChordOverRadius))
    throw InputError(spec.chord_where,
                     fmt::format("aero.{}: gives a chord of {:.4g} on a rotor of radius {:.4g} (c/R = {:.3g}); a rotor "
                                 "blade's chord is at most {} R (typically 0.03-0.1 R): check the units",
                                 spec.chord_key, 2.0 * c.aero.airfoil.semichord, R, c_over_R, kMaxChordOverRadius));
  if (spec.lock_number) {
    beam::StructuralCase probe = c;
    probe.aero.air_density = 1.0;
    const hover::RotorParameters p = hover::rotor_parameters(beam::BladeModel(probe));
    if (!(p.flap_inertia > 0))
      throw InputError(spec.where, "aero.lock_number: the blade has no mass, so a Lock number cannot set the air density");
    c.aero.air_density = *spec.lock_number * p.flap_inertia /
                         (c.aero.airfoil.lift_slope * 2.0 * c.aero.airfoil.semichord * std::pow(R, 4));
  }
}

}  // namespace rota::input
