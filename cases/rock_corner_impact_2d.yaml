# yaml-language-server: $schema=../schemas/case.schema.json
#
# A square rock dropped on its corner (2D, plane strain): a basalt square 0.1 m on a side,
# stood on one corner (its diagonal vertical), hits a rigid floor at 50 m/s.
# Reproduces: "Impact fracture of a square rock" in P. W. Cleary, "Large scale industrial
#   and geophysical flow modelling" (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt):
#   "Initial damage occurs at the impacting corner. Damage then develops in the center of
#   the block and along a diagonal path from the impact corner. Primary fragmentation
#   occurs along this diagonal. This is followed by secondary fragmentation including
#   delamination along the top and bottom edges."
# Material: basalt as the Koyna dam's base in the seed (rho 2900, K 58.3 GPa, G 26.9 GPa;
#   c_l = 5,700 m/s) with Benz & Asphaug's (1994) Weibull flaws for basalt, k = 5e34 m^-3,
#   m = 8.5 (VALIDATION.md 8): the weakest flaw of the rock (V = 0.01 m^2 x 1 m) opens at
#   eps_min = (1 / (k V))^(1/m) = 1.4e-4, a tensile stress of 13 MPa. The seed gives
#   neither the rock's size nor its speed: these are ours.
# Simplified: no plasticity or compaction of the crushed corner (the seed's rock is
#   brittle elastic too); the floor is rigid and frictionless (the seed does not say).
# Speed: at 20 m/s only the corner is crushed and the two side corners spall (by 1 ms);
#   the splitting along the diagonal that the seed shows needs the harder impact.
# Runtime: dt = cfl h / c_l = 5.7e-8 s at dx = 1 mm, 10,000 particles, 8,800 steps to
#   0.5 ms: about a minute on 1 thread (--set particles.spacing=0.002: seconds).
# Look at: damage (frames; gallery) at 0.1, 0.25 and 0.5 ms; the totals probe's
#   damaged_fraction. Measured: the corner is crushed first; a crack then runs from it
#   up the vertical diagonal and splits the square to its top corner by 0.5 ms (the
#   primary fragmentation of the seed), with a branch near the top and a secondary
#   crack from the crushed zone to the right-hand corner; the crushed corner spreads
#   over the floor as fully damaged debris.
name: rock_corner_impact_2d
description: A basalt square dropped on its corner at 50 m/s, Grady-Kipp damage
dimensions: 2

domain:
  min: [-0.1, -0.02]
  max: [0.1, 0.2]

particles:
  spacing: 0.001
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, -9.81]

materials:
  basalt:
    type: solid
    density: 2900.0
    bulk_modulus: 5.83e10
    shear_modulus: 2.69e10
    damage: {weibull_k: 5.0e34, weibull_m: 8.5, seed: 7}

bodies:
  - name: floor
    role: wall
    shape: {type: box, min: [-0.09, -0.01], max: [0.09, 0.0]}
    fluid_side: outside
  - name: rock
    role: solid
    material: basalt
    # a square of side 0.1 on its corner: the diagonal (0.1414 m) vertical, the lowest
    # corner 1 mm above the floor
    shape:
      type: polygon
      points: [[0.0, 0.001], [0.07071, 0.07171], [0.0, 0.14242], [-0.07071, 0.07171]]
    initial:
      velocity: [0.0, -50.0]

time:
  end: 5.0e-4
  cfl: 0.25

output:
  directory: runs/rock_corner_impact_2d
  interval: 5.0e-5
  fields: [velocity, stress, von_mises, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 5.0e-6}
  - {name: height, type: extent, material: basalt, axis: y, interval: 5.0e-6}

checkpoint:
  interval: 2.5e-4
  keep: 2
