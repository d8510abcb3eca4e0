# Thin aluminium tube (SI units): outer radius 25 mm, wall 1.5 mm. Closed-form check:
# GJ = G pi (ro^4 - ri^4) / 2, EI = E pi (ro^4 - ri^4) / 4, EA = E pi (ro^2 - ri^2).
rota: 1
units: SI
materials:
  al7075: {E: 71.7e9, nu: 0.33, rho: 2810}
sections:
  tube:
    type: tube
    outer_radius: 0.025
    plies: [{material: al7075, thickness: 0.0015}]
