#pragma once
// Shared blades of the rotor-level verification tests (hover closed forms, Floquet, time
// marching): the stiff blade on a spring-restrained central flap hinge of the rigid-blade closed
// forms, and the modal blade of a case about its in-vacuo equilibrium.
#include <cmath>

#include "beam_support.hpp"
#include "rota/flight/modal_blade.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::test {

constexpr double kRigidBladeRadius = 5.0, kRigidBladeMass = 30.0;  // m, kg (mass of the blade)

// A stiff uniform untwisted blade from the rotor axis to R (6 elements, 300 rpm), on a flap hinge
// at the axis whose spring gives the rigid flap frequency nu (per rev), with air of the Lock
// number gamma (the density follows from the flap inertia and the chord).
inline beam::StructuralCase rigid_flapping_blade(double nu, double gamma, double semichord = 0.15,
                                                 bool apparent_mass = true, double cd0 = 0.01) {
  const double R = kRigidBladeRadius, mass = kRigidBladeMass;
  beam::EngineeringProperties ep;
  ep.mass = mass;
  ep.EA = 1e11, ep.GJ = 1e9, ep.EI_flap = 1e10, ep.EI_lag = 1e10, ep.k_m1 = 0.02, ep.k_m2 = 0.02;
  beam::StructuralCase c = uniform_blade(beam::from_engineering(ep), 0.0, R, 6, 300);
  const double Om = c.rotor.omega(), Ib = mass * std::pow(R, 3) / 3.0;
  c.blade.root.flap_hinge = beam::HingeInput{(nu * nu - 1.0) * Ib * Om * Om, 0.0};
  c.aero.enabled = true;
  c.aero.airfoil.semichord = semichord;
  c.aero.airfoil.drag_coefficient = cd0;
  c.aero.apparent_mass = apparent_mass;
  c.aero.air_density = gamma * Ib / (c.aero.airfoil.lift_slope * 2.0 * semichord * std::pow(R, 4));
  return c;
}

// An elastic soft-in-plane hingeless blade, 4 blades, pretwisted, in air (the hover
// modal-convergence blade; the Floquet and time-marching tests' elastic blade).
inline beam::StructuralCase elastic_blade() {
  beam::EngineeringProperties ep;
  ep.mass = 10.0, ep.EA = 5e8, ep.GJ = 2.0e4, ep.EI_flap = 3.0e4, ep.EI_lag = 2.0e5, ep.k_m1 = 0.01, ep.k_m2 = 0.05;
  beam::StructuralCase c = uniform_blade(beam::from_engineering(ep), 0.25, 5.0, 8, 300);
  c.rotor.blades = 4;
  c.blade.pretwist = {{0.25, 0.0}, {5.0, -8.0}};
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.15;
  c.aero.air_density = 1.225;
  return c;
}

// The modal blade of a case, its basis `modes` rotating modes about the in-vacuo equilibrium, the
// modes alone: the axial dofs as coordinates (the default of forward flight) are stiff, 100s per
// rev (their frequencies would set the explicit RK4 step), and linearization about small
// responses does not need them.
inline flight::ModalBlade modes_only_blade(const beam::StructuralCase& c, int modes, double damping = 0.0) {
  beam::StructuralCase vacuum = c;
  vacuum.aero.enabled = false;
  const Eigen::VectorXd q_ref = structure::solve_static(beam::BladeModel(vacuum)).q;
  beam::BladeModel model(c);
  flight::ModalBasisOptions o;
  o.modes = modes;
  o.structural_damping = damping;
  o.axial_dofs = false;
  return flight::ModalBlade(model, flight::build_modal_basis(model, q_ref, o));
}

}  // namespace rota::test
