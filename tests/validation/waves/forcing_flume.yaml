# Periodic wave flume driven by a forcing zone (the seed's force attractor; issue 15):
# the same target wave as piston_flume.yaml, h = 0.5 m, T = 1.5 s, H = 0.1 m (linear
# theory k = 2.22298 1/m, L = 2.8265 m, c_g = 1.4011 m/s), made without a paddle.
# Flume: periodic along x, 11.3 m long (4.0 L), a floor and no end walls; the forcing
#   zone over 0 <= x <= L (the fluid relaxed toward the target wave, sin^2 across it,
#   beta = 10 1/s), gauges g0, g1, g2 at 2, 2.25 and 2.5 L, a damping zone from 7.8 m
#   to the end of the period (1.24 L), so that what leaves it re-enters the forcing zone
#   as still water.
# Measured over the last 3 periods, as for the paddles (tests/validation/wave_bench.py):
#   the incident height, the wavelength and the reflection coefficient.
# Scheme: as piston_flume.yaml (sound_speed 20 m/s, smoothing_ratio 2.0, artificial
#   viscosity off: with it the incident height read -15.1 % at 0.05 m, without -9.0 %;
#   -4.7 % at 0.025 m, where the wavelength is 1.2 % long and the reflection 0.010).
name: forcing_flume
description: Regular waves from a forcing zone in a periodic flume
dimensions: 2
domain:
  min: [0.0, -0.2]
  max: [11.3, 1.0]
  periodic: [true, false]
particles:
  spacing: 0.05
  smoothing_ratio: 2.0
  kernel: wendland_c2
gravity: [0.0, -9.81]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 20.0
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [11.3, 0.5]}
    initial: {hydrostatic: true}
  - name: floor
    role: wall
    shape: {type: box, min: [0.0, -0.2], max: [11.3, 0.0]}
    fluid_side: outside
wave_zones:
  - name: attractor
    type: forcing
    region: {type: box, min: [0.0, -0.1], max: [2.8265, 1.0]}
    height: 0.1
    period: 1.5
    depth: 0.5
    direction: [1.0, 0.0]
damping_zones:
  - name: beach
    region: {type: box, min: [7.8, -0.1], max: [11.3, 1.0]}
    direction: [1.0, 0.0]
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 14.0
output:
  interval: 1.0
probes:
  - {name: g0, type: gauge, position: [5.6530]}
  - {name: g1, type: gauge, position: [6.3596]}
  - {name: g2, type: gauge, position: [7.0663]}
