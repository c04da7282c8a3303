# A wall held at T_w = 400 K against a semi-infinite body at T0 = 300 K: the erfc profile
#   T = T_w + (T0 - T_w) erf(x / (2 sqrt(alpha t))) (VALIDATION.md 6a, the limit of a
#   slab of infinite effusivity; tests/validation/analytic.py held_wall_temperature).
# Fluid at rest without gravity (rho = 1000, c = 1, k = 10: alpha = 0.01 m^2/s), periodic
#   in y; the wall is the -x face of a box (the other faces open), its particles held at
#   T_w by Morris' extrapolation across the surface (physics/thermal.py). The free end
#   at x = 0.6 lies beyond 5 diffusion lengths at the end time.
# Resolution: spacing 0.01 (default suite), 0.005 (validate.py); at t = 0.25 s,
#   2 sqrt(alpha t) = 0.1 m spans 10 coarse spacings.
# Numerics: the defaults; the low sound speed lets the diffusion limit set the step.
# Expected runtime: a second (0.01), about ten seconds (0.005).
# Look at: temperature along x.
name: held_wall
description: Wall held at 400 K against a body at 300 K (erfc solution)
dimensions: 2
domain:
  min: [-0.05, 0.0]
  max: [0.65, 0.1]
  periodic: [false, true]
particles:
  spacing: 0.01
gravity: [0.0, 0.0]
materials:
  body:
    type: fluid
    density: 1000.0
    viscosity: 0.0
    sound_speed: 0.1
    thermal: {conductivity: 10.0, specific_heat: 1.0}
bodies:
  - name: body
    role: fluid
    material: body
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.1]}
    initial: {temperature: 300.0}
  - name: hot_wall
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.1]}
    open_faces: ["+x", "-y", "+y"]
    thermal: {temperature: 400.0}
time:
  end: 0.25
output:
  interval: 0.05
  fields: [temperature]
probes:
  - {name: totals, type: totals}
