# yaml-language-server: $schema=../schemas/case.schema.json
#
# 2D wave flume: a piston paddle makes regular waves in 0.5 m of water; a damping zone
# (a numerical beach) at the far end absorbs them; gauges record the surface.
# Reproduces: issue 15 validations 1 and 2 (VALIDATION.md section 9; the piston of
#   tests/validation/waves/piston_flume.yaml, with more gauges and frames): h = 0.5 m,
#   T = 1.5 s, target H = 0.1 m. Linear theory (Biesel & Suquet 1951; Dean & Dalrymple
#   1991): k = 2.22298 1/m, L = 2.8265 m, c = 1.8843 m/s, c_g = 1.4011 m/s, piston
#   H/S = 1.08205, so the paddle's stroke is S = 0.0924 m, ramped in over 2 periods.
# Flume: water 0 <= x <= 10.9 m (3.9 L), the paddle a wall box behind it at x = 0, the
#   beach from x = 7.5 m to the end wall (1.2 L: v <- v max(0, 1 - dt beta s^2),
#   beta = 10 1/s, s rising from 0 to 1 across it; physics/damping.py).
# Size: 8,720 fluid and 2,384 wall particles at spacing 0.025 m (20 in the depth).
# Expected runtime: about 3 minutes on two cores (30,858 steps to t = 19 s).
# Scheme: the defaults, with the material's sound_speed 20 m/s (9 sqrt(g h)),
#   particles.smoothing_ratio 2.0 and the artificial viscosity off. At the default
#   smoothing ratio 1.5 the wavelength is within 0.9 % at this spacing but the waves
#   lose more height (the piston's validation: -9.8 % by the gauges against -6.7 % at
#   2.0; tests/validation/waves/piston_flume.yaml). At 1.3, the default before issue 11,
#   they ran 6.5-8 % long (L = 3.01-3.06 m at 0.05 m and 0.025 m, not converging) and a
#   sloshing tank of the same k rang at T = 1.416 s instead of 1.5 s at 0.025 m and
#   0.0125 m alike; at 2.0 the wavelength is within 1.1 % and the sloshing period within
#   3 %. The default artificial viscosity (0.01)
#   damps the waves as a viscosity alpha h c / (2 (d + 2)) = 2.5e-3 m^2/s: with it the
#   incident height read 13.8 % low, without it 7.2 % (the validation's header); the
#   price is particle-scale noise in the velocity (the gallery's speckle).
# Look at: probes/g_1L.csv, g_2L.csv, g_2_25L.csv, g_2_5L.csv (1, 2, 2.25 and 2.5 L from
#   the paddle), steady from t = 8 s, and g_beach.csv inside the beach; the frames for
#   the wave train and the still water on the beach.
# Measured (first harmonic over the last 3 periods): H = 0.096 m at 1 L, 0.093 m at 2 L
#   and 2.5 L (target 0.1: the paddle makes the height, numerical dissipation takes
#   about 2 % per wavelength at this spacing; 0.093 and 0.087 m with the artificial
#   viscosity on); tests/validation/wave_bench.py on this flume: incident height
#   0.0928 m at 2-2.5 L (-7.2 %), wavelength 2.854 m (+0.96 %), reflection coefficient
#   (Goda & Suzuki 1976) 0.009.
name: wave_flume_2d
description: Regular waves from a piston paddle, absorbed by a damping zone (issue 15)
dimensions: 2

domain:
  min: [-0.5, -0.2]
  max: [11.1, 1.0]

particles:
  spacing: 0.025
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
    shape: {type: box, min: [0.0, 0.0], max: [10.9, 0.5]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.4, 0.0], max: [10.9, 0.8]}
    open_faces: ["+y"]
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [0.0, 0.8]}
    fluid_side: outside                   # a solid block: the water is in front of it
    motion:
      type: wave_paddle                   # stroke from Biesel's transfer function
      kind: piston                        # piston | flap (flap: hinge [x, y] at the bed)
      height: 0.1                         # target wave height H [m]
      period: 1.5                         # T [s]
      depth: 0.5                          # still-water depth at the paddle [m]
      ramp: 3.0                           # (1 - cos(pi t / ramp)) / 2; default 2 T

damping_zones:
  - name: beach
    region: {type: box, min: [7.5, -0.1], max: [10.9, 1.0]}
    direction: [1.0, 0.0]                 # into the zone: the damping rises along it
    strength: 10.0                        # beta at the far end [1/s] (the default)

numerics:
  artificial_viscosity: 0.0    # see the header: it damps the waves

time:
  end: 19.0

output:
  interval: 0.25
  fields: [velocity, pressure]

probes:
  - {name: g_1L, type: gauge, position: [2.8265], interval: 0.05}
  - {name: g_2L, type: gauge, position: [5.6530], interval: 0.05}
  - {name: g_2_25L, type: gauge, position: [6.3596], interval: 0.05}
  - {name: g_2_5L, type: gauge, position: [7.0663], interval: 0.05}
  - {name: g_beach, type: gauge, position: [9.5], interval: 0.05}

checkpoint:
  interval: 5.0
