# One-phase Stefan problem (VALIDATION.md 6b): a solid at its melting point T_m = 300 K
#   is melted from a wall held at T_w = 310 K. Stefan number St = c (T_w - T_m) / L = 0.1
#   (c = 1 J/kg/K, L = 100 J/kg), lambda = 0.220016, front s(t) = 2 lambda sqrt(alpha t).
# Enthalpy method: solidus 300 K, liquidus 300.1 K (a mushy range of 1 % of T_w - T_m),
#   linear solid fraction; the front is where f_s = 0.5. The body starts at the solidus,
#   fully solid. Fluid at rest without gravity (rho = 1000, k = 10: alpha = 0.01 m^2/s),
#   periodic in y; the free end at x = 0.3 is beyond the front at the end time.
# Resolution: spacing 0.01 (default suite), 0.005 (validate.py); the front reaches
#   0.1 m (10 coarse spacings) at t = 5.17 s.
# Numerics: the defaults; the low sound speed lets the diffusion limit set the step.
# Expected runtime: about 5 s (0.01), about a minute (0.005).
# Look at: solid_fraction and temperature along x.
name: stefan
description: One-phase Stefan problem, St = 0.1 (melting from a held wall)
dimensions: 2
domain:
  min: [-0.05, 0.0]
  max: [0.35, 0.1]
  periodic: [false, true]
particles:
  spacing: 0.01
gravity: [0.0, 0.0]
materials:
  pcm:
    type: fluid
    density: 1000.0
    viscosity: 0.0
    sound_speed: 0.1
    thermal: {conductivity: 10.0, specific_heat: 1.0}
    phase_change: {latent_heat: 100.0, solidus: 300.0, liquidus: 300.1}
bodies:
  - name: pcm
    role: fluid
    material: pcm
    shape: {type: box, min: [0.0, 0.0], max: [0.3, 0.1]}
    initial: {temperature: 300.0}
  - name: hot_wall
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.3, 0.1]}
    open_faces: ["+x", "-y", "+y"]
    thermal: {temperature: 310.0}
time:
  end: 5.17
output:
  interval: 0.5
  fields: [temperature, solid_fraction]
probes:
  - {name: totals, type: totals}
