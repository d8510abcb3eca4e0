# Chandra, Stemple & Chopra (J. Aircraft 27(7), 1990) graphite/epoxy box beam, CUS (15)6 layup:
# every wall carries six 0.005 in AS4/3501-6 plies at +15 deg (ROTA convention: from x1 toward the
# counter-clockwise contour direction s), giving extension-twist and shear-bending coupling.
# Geometry and material as used by the VABS reference (Yu, Hodges & Ho 2012): outer 0.953 x 0.530 in.
rota: 1
units: US
materials:
  as4: {E1: 20.59e6, E2: 1.42e6, G12: 0.87e6, G23: 0.696e6, nu12: 0.30, nu23: 0.34, rho: 1.44e-4}
sections:
  cus15:
    type: box
    width: 0.953
    height: 0.530
    walls:
      all: [{material: as4, thickness: 0.005, angle: 15, repeat: 6}]
