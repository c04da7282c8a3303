# Two semi-infinite slabs in contact (VALIDATION.md 6a): conductivity ratio 10, equal
#   rho c (rho = 1000, c = 1: alpha = 0.01 and 0.1 m^2/s), T1 = 300 K for x < 0 and T2 = 400 K for x > 0 at t = 0. The erf solution holds
#   the interface at T_i = (e1 T1 + e2 T2) / (e1 + e2) = 375.97 K (e = sqrt(k rho c)).
# Reproduces: the test of the Cleary & Monaghan (1999) harmonic-mean conduction term.
# Fluid at rest without gravity (pressure zero everywhere, so nothing moves); periodic in
#   y; the free ends at x = -0.4 and 1.0 are adiabatic and lie beyond 4 diffusion lengths
#   2 sqrt(alpha t) of their side at the end time.
# Resolution: spacing 0.01 (default suite), 0.005 (validate.py); at t = 0.25 s,
#   2 sqrt(alpha_1 t) = 0.1 m spans 10 spacings of the coarse run.
# Numerics: the defaults. The sound speed is low (nothing moves) so that the diffusion
#   limit h^2 / (6 alpha_2), not the acoustic one, sets the step.
# Expected runtime: a few seconds (0.01), about a minute (0.005).
# Look at: temperature along x (tests/validation/heat_bench.py compares every particle).
name: slabs
description: Two slabs in contact, k2 / k1 = 10 (erf solution)
dimensions: 2
domain:
  min: [-0.45, 0.0]
  max: [1.05, 0.1]
  periodic: [false, true]
particles:
  spacing: 0.01
gravity: [0.0, 0.0]
materials:
  poor:
    type: fluid
    density: 1000.0
    viscosity: 0.0
    sound_speed: 0.1
    thermal: {conductivity: 10.0, specific_heat: 1.0}
  good:
    type: fluid
    density: 1000.0
    viscosity: 0.0
    sound_speed: 0.1
    thermal: {conductivity: 100.0, specific_heat: 1.0}
bodies:
  - name: left
    role: fluid
    material: poor
    shape: {type: box, min: [-0.4, 0.0], max: [0.0, 0.1]}
    initial: {temperature: 300.0}
  - name: right
    role: fluid
    material: good
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 0.1]}
    initial: {temperature: 400.0}
time:
  end: 0.25
output:
  interval: 0.05
  fields: [temperature, velocity]
probes:
  - {name: totals, type: totals}
