# A quick structural optimization (about 15 s): a uniform hingeless soft-in-plane blade (the
# stiffnesses of the forward-flight tests: 1L 0.73, 1F 1.12, 1T 5.2 /rev) with a swept-tip element
# of 8 % R, at mu = 0.3 in propulsive trim, 2 % structural damping; the tip sweep and anhedral that
# minimize the 4/rev hub shears (J1), the torsion frequency above 3/rev and every mode damped.
# SLSQP ends at J = 0.81 (the shears down 19 %) with the sweep at its 30 deg bound.
#
#   rota optimize examples/optimization/swept_tip_quick.yaml -o out/optimization
# The blade-design cases O1-O3 of docs/optimization.md are the o1_j1.yaml ... o3_j2.yaml beside it.
rota: 1
units: SI
rotor: {blades: 4, radius: 4.91, rpm: 425, root_offset: 0.2}
blade:
  elements: 5
  stations: [{r: 0.2, properties: {EA: 1.0e8, GJ: 44809.3, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}}]
  tip: {length: 0.4, sweep_deg: 0, anhedral_deg: 0, elements: 1}
aero: {solidity: 0.07, lock_number: 5.5}
flight:
  advance_ratio: 0.3
  trim: propulsive
solution: {modes: 5, harmonics: 4, structural_damping: 0.02}
optimization:
  design_variables:
    - {name: sweep, path: blade.tip.sweep_deg, lower: 0, upper: 30}
    - {name: anhedral, path: blade.tip.anhedral_deg, lower: -10, upper: 10}
  objective: {hub_loads: J1}
  constraints:
    - {frequency: {mode: 1T, lower_per_rev: 3.0}}
    - {floquet: {max_real_per_rev: -0.005}}
  optimizer: {algorithm: slsqp, max_iterations: 20}
