# A near-rigid blade on a flap hinge in forward flight: bending and torsion stiffness 1e8 times
# m Omega^2 R^4 (how a rigid blade on a hinge is modelled), EA = 100 EI / R^2, 4 % hinge offset.
# Its modal basis carries the clamped lag and the axial modes at 4e4 to 2e6 per rev, so the
# Floquet analysis takes the Magnus integrator (solution.floquet_integrator: automatic); the 1F
# real part is the rigid blade's, -0.4905 per rev (tests/cli/test_near_rigid_cli.cpp, docs/
# theory-forward-flight.md §8).
rota: 1
units: SI
title: near-rigid hinged blade (1e8 m Omega^2 R^4), mu = 0.3
rotor: {blades: 4, radius: 5.0, rpm: 300, root_offset: 0.25}
blade:
  elements: 8
  stations: [{r: 0.25, properties: {EA: 7.402203e+15, GJ: 1.850551e+15, EI_flap: 1.850551e+15, EI_lag: 1.850551e+15, mass: 30, k_m1: 0.02, k_m2: 0.02}}]
  root: {flap_hinge: {spring: 0}}
aero: {solidity: 0.07, lock_number: 8}
flight: {advance_ratio: 0.3, weight_coefficient: 0.005, flat_plate_area_ratio: 0.01, trim: propulsive}
solution: {modes: 6, harmonics: 6}
