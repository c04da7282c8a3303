# yaml-language-server: $schema=../schemas/case.schema.json
#
# 2D floating box: a box rests in still water, then rides the waves of a piston paddle
# (issue 15; the seed's floating bodies). The paddle starts at t = 2 s.
# Reproduces: the draft and heave of issue 15 validation 3 (VALIDATION.md section 10;
#   tests/validation/floating, box.yaml at rest), then the box in regular waves.
# Box: 0.4 m x 0.2 m, density 500: mass 40 kg per metre of depth, equilibrium draft
#   d = (rho_b / rho_w) D = 0.1 m, metacentric height B^2 / (12 d) - (D - d) / 2 =
#   0.083 m; its centre starts at (2.5, 0.5). Free in surge, heave and pitch (a rigid
#   body without motion: physics/rigid.py). A 0.3 m box (GM 0.025 m) found a tilted
#   equilibrium at this spacing (tests/validation/floating/box.yaml's header).
# Waves: h = 0.5 m, T = 1.2 s, target H = 0.05 m (linear theory: k = 3.25 1/m,
#   L = 1.93 m, piston stroke S = 0.035 m), ramped in over 2 s; a damping zone from
#   x = 4.5 m to the end wall at 6 m.
# Size: 7,400 fluid and 2,124 wall particles (the box's 176) at spacing 0.02 m (10 in the
#   box's height, 25 in the depth).
# Expected runtime: about 3.5 minutes on two cores (30,167 steps to t = 12 s).
# Measured (2026-12-25): at rest (t = 1-2 s) the box's centre sits at 0.5003 m, a draft
#   of 0.0997 m (-0.26 %; tests/validation/floating: -0.10 % at the default 1.5 and
#   dx 0.02), upright within 1e-4 rad; in the waves it heaves +-0.026 m, pitches up to
#   0.12 rad and drifts 0.07 m down-wave by 12 s.
# Scheme: the defaults, with the material's sound_speed 25 m/s (11 sqrt(g h)) and
#   particles.smoothing_ratio 2.0 as in wave_flume_2d.yaml (its header: the waves keep
#   more of their height at 2.0 than at the default 1.5).
# Look at: probes/box.csv (the box's centre, its pitch `angle`, the fluid's force on
#   it), probes/g_box.csv (the surface beside it); the frames for the box heaving and
#   pitching in the wave train.
name: floating_box_2d
description: A floating box at rest, then in regular waves (issue 15)
dimensions: 2

domain:
  min: [-0.4, -0.2]
  max: [6.2, 1.0]

particles:
  spacing: 0.02
  smoothing_ratio: 2.0

gravity: [0.0, -9.81]

materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 25.0

bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [6.0, 0.5]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [6.0, 0.8]}
    open_faces: ["+y"]
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.2, 0.0], max: [0.0, 0.8]}
    fluid_side: outside
    motion: {type: wave_paddle, kind: piston, height: 0.05, period: 1.2, depth: 0.5, ramp: 2.0, start: 2.0}
  - name: box
    role: rigid                           # moves as one body under the fluid's forces
    shape: {type: box, min: [2.3, 0.4], max: [2.7, 0.6]}
    density: 500.0                        # mass, centre and inertia from the shape

damping_zones:
  - name: beach
    region: {type: box, min: [4.5, -0.1], max: [6.0, 1.0]}
    direction: [1.0, 0.0]

time:
  end: 12.0

output:
  directory: runs/floating_box_2d
  interval: 0.1
  fields: [velocity, pressure, material]

probes:
  - {name: box, type: body, body: box, interval: 0.01}
  - {name: g_box, type: gauge, position: [2.0], interval: 0.01}
  - {name: g_paddle, type: gauge, position: [1.0], interval: 0.01}

checkpoint:
  interval: 2.0
  keep: 2
