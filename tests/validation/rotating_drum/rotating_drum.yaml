# yaml-language-server: $schema=../../../schemas/case.schema.json
#
# A fully filled drum spun up from rest (issue 4, validation 4): a 2D circle of radius
# R = 0.1 m full of a viscous liquid (nu = 1e-2 m^2/s), no gravity; the no-slip wall turns
# at omega = 2 pi rad/s from t = 0. The liquid spins up on the viscous time R^2 / nu =
# 1 s (slowest Bessel mode decays as exp(-j1^2 nu t / R^2), j1 = 3.83, i.e. in 0.07 s) and
# then turns as a solid body: its angular velocity L / I = sum m (r x v) / sum m r^2 must
# reach omega within 3 %.
# Resolution: spacing 0.005 (R/dx = 20, about 1,250 fluid particles).
# Expected runtime: about 15 s to t = 1.0 s.
# Look at: the angular velocity of the fluid against time, and the velocity field.
name: rotating_drum
description: Spin-up of a fully filled drum to solid-body rotation
dimensions: 2
domain:
  min: [-0.15, -0.15]
  max: [0.15, 0.15]
particles:
  spacing: 0.005
materials:
  liquid:
    type: fluid
    density: 1000.0
    viscosity: 10.0          # nu = 1e-2 m^2/s
    sound_speed: 10.0        # 16 x the rim speed omega R = 0.63 m/s
bodies:
  - name: liquid
    role: fluid
    material: liquid
    shape: {type: sphere, center: [0.0, 0.0], radius: 0.1}
  - name: drum
    role: wall
    shape: {type: sphere, center: [0.0, 0.0], radius: 0.1}
    motion: {type: rotation, center: [0.0, 0.0], angular_velocity: 6.283185307179586}
time:
  end: 1.0
  cfl: 0.25
output:
  interval: 0.1
probes:
  - {name: drum, type: body, body: drum, interval: 0.05}
