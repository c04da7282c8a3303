# Damage restart bit for bit (tests/regression/test_restart_damage.py): two brittle
# bars pulled apart by their held ends, one with the Grady-Kipp growth (and a
# pre-damaged band), one with the Benz-Asphaug per-flaw growth; the ends move apart at
# 2 x 0.5 m/s, a strain rate of 2.5 1/s, so the bars crack within 10 ms. Runs in a
# few seconds.
name: damage_restart_2d
description: restart fixture for brittle damage
dimensions: 2
domain: {min: [-0.1, -0.1], max: [0.5, 0.3]}
particles: {spacing: 0.01}
gravity: [0.0, 0.0]
materials:
  rock:
    type: solid
    density: 1000.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.25
    damage: {weibull_k: 1.0e20, weibull_m: 6.0, seed: 3}
  glass:
    type: solid
    density: 1000.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.25
    damage: {weibull_k: 1.0e20, weibull_m: 6.0, growth: benz_asphaug}
bodies:
  - name: upper
    role: solid
    material: rock
    shape: {type: box, min: [0.0, 0.12], max: [0.4, 0.18]}
    initial: {damage: "0.3 * (abs(x - 0.25) < 0.02)"}
    held:
      - region: {type: box, min: [-0.01, 0.11], max: [0.03, 0.19]}
        motion: {type: linear, velocity: [-0.5, 0.0]}
      - region: {type: box, min: [0.37, 0.11], max: [0.41, 0.19]}
        motion: {type: linear, velocity: [0.5, 0.0]}
  - name: lower
    role: solid
    material: glass
    shape: {type: box, min: [0.0, 0.0], max: [0.4, 0.06]}
    held:
      - region: {type: box, min: [-0.01, -0.01], max: [0.03, 0.07]}
        motion: {type: linear, velocity: [-0.5, 0.0]}
      - region: {type: box, min: [0.37, -0.01], max: [0.41, 0.07]}
        motion: {type: linear, velocity: [0.5, 0.0]}
time: {end: 0.01, cfl: 0.25}
output:
  interval: 0.0025
  fields: [velocity, pressure, stress, damage, active_flaws]
probes:
  - {name: energy, type: totals, interval: 0.0005}
  - {name: crack, type: point, material: rock, position: [0.2, 0.15], fields: [damage, active_flaws]}
checkpoint: {interval: 0.005}
