#include "rota/hover/rotor_parameters.hpp"

#include <cmath>

#include "rota/beam/blade_element.hpp"

namespace rota::hover {

RotorParameters rotor_parameters(const beam::BladeModel& model) {
  const beam::StructuralCase& c = model.input();
  RotorParameters p;
  const double R = c.rotor.radius, chord = 2.0 * c.aero.airfoil.semichord;
  p.disk_area = M_PI * R * R;
  p.chord_over_radius = chord / R;
  p.solidity = c.rotor.blades * chord / (M_PI * R);
  for (const auto& e : model.elements())
    for (std::size_t g = 0; g < e.points.size(); ++g) {
      const double r = e.points[g].radius;
      p.flap_inertia += e.weights[g] * e.points[g].section.mass * r * r;
    }
  if (p.flap_inertia > 0)
    p.lock_number = c.aero.air_density * c.aero.airfoil.lift_slope * chord * std::pow(R, 4) / p.flap_inertia;
  return p;
}

double thrust_coefficient_per_force(const beam::BladeModel& model) {
  const beam::StructuralCase& c = model.input();
  const double R = c.rotor.radius, OR = model.omega() * R;
  return c.rotor.blades / (c.aero.air_density * M_PI * R * R * OR * OR);
}

RotorCoefficients rotor_coefficients(const beam::BladeModel& model, const beam::AirloadResultant& loads) {
  const double k = thrust_coefficient_per_force(model);
  return {k * loads.force.z(), -k * loads.moment.z() / model.input().rotor.radius};
}

}  // namespace rota::hover
