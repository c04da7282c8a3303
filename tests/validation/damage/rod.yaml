# yaml-language-server: $schema=../../../schemas/case.schema.json
# A brittle rod pulled apart at a constant strain rate (issue 14, validation 3; the
# Grady (1982) fragmentation set-up, VALIDATION.md 8): a 2D rod 0.1 m long and 5
# particles thick (1.25 mm at dx = 0.25 mm; the runner keeps 5 dx) of the Koyna dam's concrete (rho 2400, K 16.7
# GPa, G 8.1 GPa, Weibull k = 5.27e18 m^-3, m = 5.3; seed), its ends held over 5 mm and
# moving apart at +-rate L / 2 while the rest starts from the homogeneous stretching
# v_x = rate (x - 0.05). The runner (damage_bench.run_rod) sets the rate with
#   --set bodies[0].initial.velocity=["<rate>*(x - 0.05)", 0.0]
#         bodies[0].held[0].motion.velocity=[<-rate L/2>, 0.0]  (and held[1] with +)
#         bodies[0].shape.max=[0.1, <5 dx>]
# and runs to a fixed total strain. The weakest flaw of the rod opens at
# eps_min = (1 / (k V))^(1/m) = 1.6e-3 (V = 0.1 x 0.00125 x 1 m^3); the rate here is
# 1e3 1/s. Resolution: Grady's fragment size falls as rate^(-2/3), about 1.5 mm at 1e4
# 1/s, and a fragment is separated only by a fully damaged band at least two particles
# wide (the kernel support links particles 2.6 dx apart). At dx = 1 mm and 0.5 mm the
# rod at 1e4 1/s is pulverised (every free particle at D = 1: no fragment left), so the
# count is 3, 23, 0 and 7, 19, 0; at 0.25 mm it is 5, 20, 64 (tests/validation/damage).
# Runtime: dt = cfl h / c_l = 2.4e-8 s (c_l = 3390 m/s), 2,000 particles, 12,500 steps
# at 1e2 1/s: seconds.
name: rod
description: brittle rod under constant tensile strain rate
dimensions: 2
domain: {min: [-0.05, -0.05], max: [0.15, 0.05]}
particles: {spacing: 0.00025}
gravity: [0.0, 0.0]
materials:
  concrete:
    type: solid
    density: 2400.0
    bulk_modulus: 1.67e10
    shear_modulus: 8.1e9
    damage: {weibull_k: 5.27e18, weibull_m: 5.3, seed: 1}
bodies:
  - name: rod
    role: solid
    material: concrete
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.00125]}
    initial:
      velocity: ["1000.0*(x - 0.05)", 0.0]
    held:
      - region: {type: box, min: [-0.01, -0.01], max: [0.005, 0.015]}
        motion: {type: linear, velocity: [-50.0, 0.0]}
      - region: {type: box, min: [0.095, -0.01], max: [0.11, 0.015]}
        motion: {type: linear, velocity: [50.0, 0.0]}
time: {end: 3.0e-5, cfl: 0.25}
output:
  interval: 5.0e-6
  fields: [velocity, stress, damage, active_flaws]
probes:
  - {name: energy, type: totals, interval: 1.0e-6}
