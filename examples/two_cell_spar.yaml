# A two-cell composite box spar of a rotor blade (the kind of section of NASA CR-4665, Fig. 7.1):
# a front cell and a rear cell split by a vertical web. Horizontal walls (20/-20/20/-20) give
# flap bending-twist coupling when the top and bottom carry opposite angles (CAS-like); the
# vertical walls and the web are (45/-45)s for torsion stiffness. Dimensions in inches.
rota: 1
units: US
materials:
  as4: {E1: 20.59e6, E2: 1.42e6, G12: 0.87e6, G23: 0.696e6, nu12: 0.30, nu23: 0.34, rho: 1.44e-4}
sections:
  two_cell:
    type: box
    width: 2.06
    height: 1.025
    walls:
      top:    [{material: as4, thickness: 0.01, angle: 20}, {material: as4, thickness: 0.01, angle: -20},
               {material: as4, thickness: 0.01, angle: 20}, {material: as4, thickness: 0.01, angle: -20}]
      bottom: [{material: as4, thickness: 0.01, angle: -20}, {material: as4, thickness: 0.01, angle: 20},
               {material: as4, thickness: 0.01, angle: -20}, {material: as4, thickness: 0.01, angle: 20}]
      left:   [{material: as4, thickness: 0.01, angle: 45}, {material: as4, thickness: 0.01, angle: -45},
               {material: as4, thickness: 0.01, angle: -45}, {material: as4, thickness: 0.01, angle: 45}]
      right:  [{material: as4, thickness: 0.01, angle: 45}, {material: as4, thickness: 0.01, angle: -45},
               {material: as4, thickness: 0.01, angle: -45}, {material: as4, thickness: 0.01, angle: 45}]
    webs:
      - x2: -0.35
        plies: [{material: as4, thickness: 0.01, angle: 45}, {material: as4, thickness: 0.01, angle: -45},
                {material: as4, thickness: 0.01, angle: -45}, {material: as4, thickness: 0.01, angle: 45}]
