# Chandra, Stemple & Chopra (J. Aircraft 27(7), 1990) graphite/epoxy box beam, CAS (15) layup:
# top wall (15)6, bottom wall (-15)6 (opposite angles in ROTA's counter-clockwise convention, i.e.
# fibres parallel in space), side walls (15/-15)3; gives flap bending-twist coupling.
# Outer 0.953 x 0.53 in, six 0.005 in AS4/3501-6 plies (NABSA reference geometry).
rota: 1
units: US
materials:
  as4: {E1: 20.59e6, E2: 1.42e6, G12: 0.87e6, G23: 0.696e6, nu12: 0.30, nu23: 0.34, rho: 1.44e-4}
sections:
  cas15:
    type: box
    width: 0.953
    height: 0.530
    walls:
      top:    [{material: as4, thickness: 0.005, angle: 15, repeat: 6}]
      bottom: [{material: as4, thickness: 0.005, angle: -15, repeat: 6}]
      left:   [{material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15},
               {material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15},
               {material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15}]
      right:  [{material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15},
               {material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15},
               {material: as4, thickness: 0.005, angle: 15}, {material: as4, thickness: 0.005, angle: -15}]
