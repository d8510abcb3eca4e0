rota: 1
units: SI
title: isotropic soft-in-plane hingeless blade with a swept tip, torsion frequency
  3.263/rev
rotor:
  blades: 4
  radius: 4.91
  rpm: 425
  precone_deg: 0
  root_offset: 0
  collective_deg: 0
blade:
  elements: 11
  pretwist_deg:
    root: 0
    tip: 0
  stations:
  - r: 0
    properties:
      EA: 100000000.0
      GJ: 17771.7
      EI_flap: 74267.6
      EI_lag: 225086.0
      mass: 6.46
      k_m1: 0.0
      k_m2: 0.12275
  tip:
    length: 0.3928
    sweep_deg: 28.0
    anhedral_deg: 0
    elements: 1
  root: hingeless
aero:
  solidity: 0.07
  lock_number: 5.5
  lift_slope: 6.283185307
  drag_coefficient: 0.01
hover:
  ct_over_sigma: 0.07
  inflow: momentum
stability:
  method: full
  axial: kept
  eigenvalues: 16
modes:
  count: 8
