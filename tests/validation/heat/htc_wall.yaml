# A wall exchanging heat through a coefficient h = 200 W/m^2/K with T_inf = 400 K,
#   against a semi-infinite body at T0 = 300 K: the convective solution
#   (T - T0) / (T_inf - T0) = erfc(u) - exp(h x / k + h^2 alpha t / k^2)
#   erfc(u + h sqrt(alpha t) / k), u = x / (2 sqrt(alpha t)) (Carslaw & Jaeger sec. 2.7;
#   tests/validation/analytic.py convective_wall_temperature). At the end time
#   h sqrt(alpha t) / k = 1: the face sits half-way between T0 and T_inf.
# The body of held_wall.yaml (rho = 1000, c = 1, k = 10: alpha = 0.01 m^2/s), its -x
#   face a heat-transfer wall: the flux h (T_a - T_inf) is spread over the fluid near
#   the wall by the kernel's surface delta (physics/thermal.py).
# Resolution: spacing 0.005 (default suite), 0.0025 (validate.py). At 0.01 the profile
#   next to the wall is 2.7 % of T_inf - T0 off (tolerance 2 %): the flux takes the
#   temperature of the particles within a smoothing length of the face, not the face's
#   own; the error halves with the spacing (1.3 % at 0.005).
# Numerics: the defaults; the low sound speed lets the diffusion limit set the step.
# Expected runtime: a second (0.01), about ten seconds (0.005).
# Look at: temperature along x; heat_into_walls (negative: the wall heats the body).
name: htc_wall
description: Heat-transfer wall (h = 200 W/m^2/K to 400 K) against a body at 300 K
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
  - name: convective_wall
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.1]}
    open_faces: ["+x", "-y", "+y"]
    thermal: {heat_transfer_coefficient: 200.0, temperature: 400.0}
time:
  end: 0.25
output:
  interval: 0.05
  fields: [temperature]
probes:
  - {name: totals, type: totals}
