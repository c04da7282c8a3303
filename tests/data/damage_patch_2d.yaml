# Damage validation 2 (tests/unit/test_damage_growth.py): a 10 x 10 patch of brittle
# solid, every particle clamped, so the tension the test gives it (through the density)
# stays constant while its damage grows. Slow cracks (crack_speed 0.012) keep the time
# to D = 1 at a few hundred steps. Runs in about a second.
name: damage_patch_2d
description: constant-strain damage patch
dimensions: 2
domain: {min: [-0.1, -0.1], max: [0.2, 0.2]}
particles: {spacing: 0.01}
gravity: [0.0, 0.0]
materials:
  rock:
    type: solid
    density: 1000.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.25
    damage: {weibull_k: 1.0e20, weibull_m: 6.0, crack_speed: 0.012}
bodies:
  - name: patch
    role: solid
    material: rock
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.1]}
    held:
      - region: {type: box, min: [-0.01, -0.01], max: [0.11, 0.11]}
time: {end: 0.02, cfl: 0.25}
output: {interval: 0.02}
