# yaml-language-server: $schema=../schemas/case.schema.json
#
# Impact on a rock block crossed by strata and a joint (2D, plane strain): a basalt
# block 0.2 m wide and 0.1 m tall on a rigid floor, with two pre-damaged strata dipping
# at 20 degrees (bands 6 mm thick, D = 0.8) and one vertical joint (4 mm, D = 0.9) at
# x = 0.04, is hit at the top centre by a steel disc (radius 10 mm) at 50 m/s.
# Reproduces: "Fracture pattern in the rock" in P. W. Cleary, "Large scale industrial
#   and geophysical flow modelling" (CSIRO; seed): "Strata and rock joints are
#   represented as bands with initial damage. The damage modifies the transmission of
#   stress and controls the subsequent fracture behaviour."
# Material: basalt (rho 2900, K 58.3 GPa, G 26.9 GPa) with Benz & Asphaug's (1994)
#   Weibull flaws (k = 5e34 m^-3, m = 8.5; eps_min = 1.3e-4 for V = 0.02 m^3); the disc
#   is elastic steel (E 200 GPa, nu 0.3). The band geometry and the impact are ours: the
#   seed shows a picture without numbers.
# Expected: a pre-damaged band carries 20 % of the tension and shear of intact rock
#   (10 % in the joint), so it reflects the stress waves from the impact and steers the
#   cracks. Measured (gallery, 0.2 ms): a fan of radial cracks from the impact that stops
#   at the upper stratum, except one crack that crosses it and runs on to the lower
#   one; the upper stratum and the joint go to D = 1 along their whole length (the
#   waves they trap finish them), the lower stratum only in patches, and the rock
#   below the lower stratum and right of the joint stays intact.
# Runtime: dt = 5.7e-8 s at dx = 1 mm, 20,300 particles, 3,500 steps to 0.2 ms: 2-3
#   minutes on 2 cores.
# Look at: damage at 0, 0.1 and 0.2 ms (gallery).
name: rock_strata_2d
description: Steel disc impact on a basalt block with pre-damaged strata and a joint
dimensions: 2

domain:
  min: [-0.12, -0.02]
  max: [0.12, 0.16]

particles:
  spacing: 0.001
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0]

materials:
  basalt:
    type: solid
    density: 2900.0
    bulk_modulus: 5.83e10
    shear_modulus: 2.69e10
    damage: {weibull_k: 5.0e34, weibull_m: 8.5, seed: 11}
  steel:
    type: solid
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3

bodies:
  - name: floor
    role: wall
    shape: {type: box, min: [-0.11, -0.01], max: [0.11, 0.0]}
    fluid_side: outside
  - name: block
    role: solid
    material: basalt
    shape: {type: box, min: [-0.1, 0.0], max: [0.1, 0.1]}
    initial:
      # strata: |y - 0.364 x - c| cos(20 deg) < 3 mm for c = 0.035 and 0.065; the joint:
      # |x - 0.04| < 2 mm
      damage: >-
        where(abs(x - 0.04) < 0.002, 0.9,
        where(abs(y - 0.364*x - 0.035)*0.9397 < 0.003, 0.8,
        where(abs(y - 0.364*x - 0.065)*0.9397 < 0.003, 0.8, 0.0)))
  - name: disc
    role: solid
    material: steel
    shape: {type: sphere, center: [0.0, 0.1115], radius: 0.01}
    initial:
      velocity: [0.0, -50.0]

time:
  end: 2.0e-4
  cfl: 0.25

output:
  directory: runs/rock_strata_2d
  interval: 2.0e-5
  fields: [velocity, stress, von_mises, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 5.0e-6}

checkpoint:
  interval: 1.0e-4
  keep: 2
