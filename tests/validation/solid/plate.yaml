# yaml-language-server: $schema=../../../schemas/case.schema.json
# The plate of cases/elastic_gate_2d.yaml, dry: rubber 0.1 m tall and 5 mm thick
# (E = 10 MPa, nu = 0.3, rho = 1100, plane strain), its 15 mm root below y = 0 held
# (clamped). solid_bench.run_plate_static loads it with a uniform body force across
# its thickness and solves for the static deflection of the SPH elastic operator
# (linear: small displacement, no artificial stress, which does not act on a smooth
# field); the reference is the Euler-Bernoulli cantilever under a uniform load,
# w(s) = q s^2 (6 L^2 - 4 L s + s^2) / (24 E' I), E' = E / (1 - nu^2), I = t^3 / 12.
# It isolates the stiffness of a plate a few particles thick, which the gate's 5 %
# tolerance (issue 13) needs: 4 particles across at dx = 1.25 mm, 5 at 1 mm, 8 at
# 0.625 mm (--set particles.spacing=...).
# Runtime: seconds (no time stepping; 2 solid passes per column group of the operator).
name: plate_static
description: Dry elastic plate clamped at its foot, for the static deflection
dimensions: 2
domain: {min: [-0.01, -0.03], max: [0.02, 0.11]}
particles: {spacing: 0.00125}
gravity: [0.0, 0.0]
materials:
  rubber:
    type: solid
    density: 1100.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.3
bodies:
  - name: plate
    role: solid
    material: rubber
    shape: {type: box, min: [0.0, -0.015], max: [0.005, 0.1]}
    held:
      - region: {type: box, min: [-0.01, -0.02], max: [0.015, 0.0]}
numerics:
  artificial_stress: 0.0
time: {end: 0.1, cfl: 0.25}
output: {interval: 0.01}
