# SPHERIC benchmark 2: 3D dam break onto a box obstacle (MARIN experiment).
# Reproduces: Kleefsman et al., JCP 206 (2005) 363; ERCOFTAC SIG SPHERIC Test-case 2,
#   Release 1.1 (Issa & Violeau 2006). Geometry and the experiment's summary numbers
#   (arrival times, maxima) in VALIDATION.md section 2 and tests/validation/analytic.py.
#   Tank 3.22 x 1.0 x 1.0 m, water 1.228 x 1.0 x 0.55 m at x in [1.992, 3.22], box
#   0.161 x 0.403 x 0.161 m centred at x = 0.744, y = 0.5.
# Compared (tests/validation/validation_bench.py run_spheric2; scripts/validate.py only):
#   H2 and H4 at t = 0.5, 1 and 2 s, the rise of P1, and the arrivals and maxima of the
#   raw experiment file (tests/validation/analytic.py SPHERIC2_*).
# Scheme: the defaults (Wendland C2, h = 1.5 dx, delta-SPH, shifting, dynamic-particle
#   walls); the material's sound speed is the case's.
# Measured (2026-12-25): it misses at 0.04 m and blows up from 0.7 s at 0.03 m; with
#   shifting off or artificial viscosity 0.05 it stays calm (README, known gaps).
# Look at: gauges H1-H4 (height), point probes P1, P3 on the box's front face.
name: spheric2
description: SPHERIC test 2, 3D dam break with a box obstacle (coarse)
dimensions: 3
domain:
  min: [-0.2, -0.2, -0.2]
  max: [3.42, 1.2, 1.3]
particles:
  spacing: 0.04
  kernel: wendland_c2
gravity: [0.0, 0.0, -9.81]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 40.0          # about 10 x sqrt(2 g 0.55) x 2
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [3.22, 1.0, 1.0]}
    open_faces: ["+z"]
  - name: container
    role: wall
    fluid_side: outside
    shape: {type: box, min: [0.6635, 0.2985, -0.2], max: [0.8245, 0.7015, 0.161]}
time:
  end: 3.0
output:
  interval: 0.1
probes:
  - {name: H1, type: gauge, position: [0.496, 0.5], interval: 0.01}
  - {name: H2, type: gauge, position: [0.992, 0.5], interval: 0.01}
  - {name: H3, type: gauge, position: [1.488, 0.5], interval: 0.01}
  - {name: H4, type: gauge, position: [2.638, 0.5], interval: 0.01}
  - {name: P1, type: point, position: [0.8245, 0.5, 0.021], fields: [pressure], interval: 0.002}
  - {name: P3, type: point, position: [0.8245, 0.5, 0.101], fields: [pressure], interval: 0.002}
