# yaml-language-server: $schema=../schemas/case.schema.json
#
# Water against an elastic plate (2D, plane strain): a rubber plate 0.1 m tall and 5 mm
# thick (E = 10 MPa, nu = 0.3, rho = 1100), clamped at its foot (its 15 mm root below
# the floor is held), with water 0.1 m deep and 0.2 m wide on one side, released at
# rest (hydrostatic) at t = 0. Issue 13, validation 5: once settled, the tip should
# deflect w0 L^4 / (30 E' I) = 28.6 mm (w0 = rho g L, E' = E / (1 - nu^2), I = t^3 / 12),
# the Euler-Bernoulli cantilever under the triangular water load. At that deflection
# the geometry is not linear: the large-deflection cantilever under the water's
# follower load reaches 31.6 mm (+10.6 %) with its tip 5.8 mm under the water, so the
# water spills and the check compares with the large-deflection value at the level the
# run settles to (tests/validation/solid_bench.run_gate; scripts/validate.py --only
# elastic_gate).
# Measured at dx = 1.25 mm (4 particles across the plate): the tip swings between 33 and
#   58 mm after its first overshoot and averages 47.5 mm over t = 0.1-0.6 s, while water
#   spills over the bent tip (the plate is as tall as the water) and the level far from
#   the plate falls to 0.079 m and sloshes back to 0.089 m (mean 0.0857 m; 710 particles
#   leave the domain); the large-deflection reference at that level is 16.4 mm (linear
#   16.0 mm). The validation fails by a factor of three (+189 %, from that run's mean;
#   +198 % against the linear value), and the cause is known: at the default scheme an
#   SPH plate 4 particles thick bends 1.6 times too far under a static load (the same
#   plate dry under its own weight times 5: +63 % at 4 across, +17 % at 8; the
#   cantilever's period, +18 % at 5 across, +4.5 % at 10), so 5 % needs about 15
#   particles across, dx = 0.33 mm and 150,000 particles here. What would close it is a
#   solid operator accurate at a few particles across the thickness (issue 13's note).
# Runtime: dt = cfl h / c_l = 3.7e-6 s (c_l = 110.6 m/s), 14,000 particles, 164,000
#   steps to 0.6 s: 21 minutes on 1 thread.
# Look at: the tip (probe `tip`: the plate's largest x), the water level (gauge `level`),
#   pressure and the plate's von Mises stress (frames; gallery).
name: elastic_gate_2d
description: Still water released against an elastic plate clamped at its foot
dimensions: 2

domain:
  min: [-0.21, -0.03]
  max: [0.07, 0.15]

particles:
  spacing: 0.00125
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, -9.81]

materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    reference_velocity: 1.4     # sqrt(2 g H): c = 14 m/s
  rubber:
    type: solid
    density: 1100.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.3

bodies:
  - name: tank
    role: wall
    # the floor and back wall of the water; open at +x, where the plate stands
    shape: {type: box, min: [-0.2, 0.0], max: [0.0, 0.14]}
    open_faces: ["+y", "+x"]
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [-0.2, 0.0], max: [0.0, 0.1]}
  - name: plate
    role: solid
    material: rubber
    shape: {type: box, min: [0.0, -0.015], max: [0.005, 0.1]}
    held:
      - region: {type: box, min: [-0.01, -0.02], max: [0.015, 0.0]}

time:
  end: 0.6
  cfl: 0.25

output:
  directory: runs/elastic_gate_2d
  interval: 0.02
  fields: [velocity, pressure, stress, von_mises]

probes:
  - {name: tip, type: extent, material: rubber, axis: x, interval: 0.001}
  - {name: level, type: gauge, position: [-0.15], interval: 0.005}
  - {name: energy, type: totals, interval: 0.005}

checkpoint:
  interval: 0.3
  keep: 2
