# yaml-language-server: $schema=../schemas/case.schema.json
#
# The Koyna dam in an earthquake (2D, plane strain): the non-overflow section of the
# Koyna gravity dam (103 m high, 70 m at the base, 14.8 m crest, the downstream face's
# knee at 66.5 m) in brittle concrete, bonded to an elastic basalt foundation block
# (126 m x 18 m) whose bottom 3 m are driven by a ground acceleration table.
# Reproduces: "Dam failure under earthquake load" in P. W. Cleary, "Large scale
#   industrial and geophysical flow modelling" (CSIRO; seed): "Dam wall: Concrete
#   Density = 2400 kg/m^3, Bulk Mod. = 16.7 GPa, Shear Mod. = 8.1 GPa, Damage parameters
#   k = 5.27e18, m = 5.3. Base: Basalt Density = 2900 kg/m^3, Bulk Mod. = 58.3 GPa, Shear
#   Mod. = 26.9 GPa. SPH discretisation: # particles = 5,856." and: "Earthquake excitation
#   of the ground under the dam wall. Ground is elastic. Concrete dam wall is brittle
#   elastic. Complex interaction of reflected waves within the structure lead to rapidly
#   varying concentrations of stress that drive fracture behaviour."
# Here: 3,590 dam and 2,268 base particles at dx = 1 m (5,858). The dam is `bonded_to` the
#   base, so tension and shear cross the joint (bodies are otherwise only in contact).
#   The weakest flaw of the dam (V = 3,589 m^3) opens at eps_min = (1 / (k V))^(1/m) =
#   6.6e-5, a tension of 1.8 MPa (K + 4G/3 = 27.5 GPa).
# Ground motion: cases/geometry/koyna_ground_motion.csv (scripts/make_case_geometry.py):
#   synthetic, with the peaks usually quoted for the 1967 record's transverse and
#   vertical components (0.49 g and 0.34 g), 1-10 Hz, strong from 1.5 s to 3 s and
#   decaying after; not the record itself, which is not in this repository. Gravity is
#   ramped in over the first second (numerics.gravity_ramp), so the dam carries its
#   weight before the ground moves.
# Simplified: no reservoir (the seed's account has none; Koyna's water stood 91.75 m
#   deep in 1967); the foundation's sides and bottom reflect waves (no absorbing
#   boundary), which the seed's "reflected waves" may include; the dam profile's upstream
#   batter is left out.
# Expected (seed and 1967): cracking where the downstream slope changes (the knee at
#   66.5 m: the stress concentration of the neck), driven by the horizontal shaking.
# Measured: no damage under the dam's weight (to 2.0 s); in the strongest shaking,
#   between 2.0 and 2.2 s, a crack runs horizontally through the neck at 64-67 m, from
#   the downstream knee to the upstream face, and cuts the top 37 m of the dam off
#   (damaged_fraction 1.0 % at 2.2 s, 1.5 % at 5 s, with a few isolated damaged
#   particles elsewhere); the heel and the foundation joint stay intact.
# Runtime: dt = cfl h / c_l = 5.7e-5 s (basalt, c_l = 5,700 m/s), 5,858 particles, 88,000
#   steps to 5 s: about 5 minutes on 2 cores.
# Look at: damage at 1.5 s (after settling), 2.5 s and 5 s (gallery); the crest's
#   velocity (point probe) against the ground's; damaged_fraction in the totals probe.
name: koyna_dam_2d
description: Koyna dam on an elastic foundation under ground shaking, Grady-Kipp damage
dimensions: 2

domain:
  min: [-40.0, -25.0]
  max: [110.0, 115.0]

particles:
  spacing: 1.0
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, -9.81]

materials:
  concrete:
    type: solid
    density: 2400.0
    bulk_modulus: 1.67e10
    shear_modulus: 8.1e9
    damage: {weibull_k: 5.27e18, weibull_m: 5.3, seed: 1967}
  basalt:
    type: solid
    density: 2900.0
    bulk_modulus: 5.83e10
    shear_modulus: 2.69e10

bodies:
  - name: foundation
    role: solid
    material: basalt
    shape: {type: box, min: [-28.0, -18.0], max: [98.0, 0.0]}
    held:
      - region: {type: box, min: [-30.0, -20.0], max: [100.0, -15.0]}
        motion: {type: table, file: geometry/koyna_ground_motion.csv, kind: acceleration}
  - name: dam
    role: solid
    material: concrete
    bonded_to: foundation
    shape:
      type: polygon
      points: [[0.0, 0.0], [70.0, 0.0], [19.25, 66.5], [14.8, 103.0], [0.0, 103.0]]

numerics:
  gravity_ramp: 1.0

time:
  end: 5.0
  cfl: 0.25

output:
  directory: runs/koyna_dam_2d
  interval: 0.1
  fields: [velocity, stress, von_mises, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 0.01}
  - {name: crest, type: point, material: concrete, position: [7.4, 102.0], fields: [velocity], interval: 0.005}

checkpoint:
  interval: 2.5
  keep: 2
