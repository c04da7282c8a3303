# Focused wave group: a JONSWAP-shaped group from a piston paddle whose crests meet at
#   one place and time, absorbed by a damping zone.
# Reproduces: issue 15, the focused irregular paddle (Baldock, Swan & Taylor, Phil.
#   Trans. R. Soc. Lond. A 354 (1996) 649): h = 0.5 m, T_p = 1.3 s (L_p = 2.312 m,
#   k_p h = 1.359, c_g = 1.210 m/s), gamma 3.3, 100 components over 0.5-2.0 f_p (above
#   2 f_p the components are shorter than 0.6 m, 12 dx at 0.05 m, and slower than 0.51
#   m/s), linear crest A = 0.05 m (k_p A = 0.136) at x_f = 5.0 m (2.16 L_p) at
#   t_f = 10.0 s. Linear theory's largest crests at the gauges: 0.0420, 0.0474, 0.05,
#   0.0474, 0.0420 m at 9.38, 9.68, 10.0, 10.32, 10.62 s (the largest at x_f at t_f);
#   its deepest trough at x_f within T_p of t_f -0.0398 m.
# Flume: water 0 <= x <= 10 m; paddle at x = 0 (a wall box behind the water, moving
#   along +x); gauges g0-g4 at 4.0, 4.5, 5.0, 5.5 and 6.0 m; a damping zone from 7.0 m
#   to the end wall (1.3 L_p, quadratic ramp, beta = 10 1/s).
# Measured (tests/validation/wave_bench.py, run_focused): each gauge's largest crest and
#   deepest trough over the run (samples every 0.02 s, a parabola through the extreme
#   and its neighbours); checks: the time of the largest crest at x_f within T_p / 10 of
#   t_f, the largest crest over the gauges at x_f, its height within 15 % of A; the
#   trough beside it reported (second-order bound waves raise crests and troughs).
# Scheme: as piston_flume.yaml: sound_speed 20 m/s, smoothing_ratio 2.0 and artificial
#   viscosity off (with it the crest at x_f read -31.4 % at 0.05 m and -14.7 % at
#   0.025 m; without, -23.8 % and -7.3 %).
# Resolution: spacing 0.05 m (10 particles in the depth, A = 1 dx) in the default suite
#   (22 s at 1 thread); 0.025 m in scripts/validate.py (about 5 minutes).
# Measured: the crest's time passes at both (9.970 s at 0.05 m, 9.960 s at 0.025 m: the
#   group focuses on time). At 0.05 m numerical dissipation (A = 1 dx) lowers the crests
#   faster than the group focuses: 0.0402, 0.0397, 0.0381, 0.0360, 0.0340 m at 4-6 m,
#   the largest at g0, and 0.0381 m at x_f is 23.8 % low (trough -0.0280 m); at 0.025 m
#   they are 0.0425, 0.0457, 0.0464, 0.0449, 0.0423 m, the largest at x_f, 7.3 % low
#   (trough -0.0330 m; linear theory 0.0420, 0.0474, 0.05, 0.0474, 0.0420 m, trough
#   -0.0398 m). The crests stand 1.36 (0.05 m) and 1.40 (0.025 m) times the trough's
#   depth, linear theory's 1.26: second-order bound waves.
name: focused_flume
description: A focused wave group from an irregular piston paddle
dimensions: 2
domain:
  min: [-0.5, -0.2]
  max: [10.2, 1.0]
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
    shape: {type: box, min: [0.0, 0.0], max: [10.0, 0.5]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.4, 0.0], max: [10.0, 0.8]}
    open_faces: ["+y"]
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [0.0, 0.8]}
    fluid_side: outside
    motion:
      type: wave_paddle
      kind: irregular
      peak_period: 1.3
      band: [0.5, 2.0]
      depth: 0.5
      focus: {time: 10.0, position: 5.0, crest: 0.05}
damping_zones:
  - name: beach
    region: {type: box, min: [7.0, -0.1], max: [10.0, 1.0]}
    direction: [1.0, 0.0]
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 11.5
output:
  interval: 1.0
probes:
  - {name: g0, type: gauge, position: [4.0]}
  - {name: g1, type: gauge, position: [4.5]}
  - {name: g2, type: gauge, position: [5.0]}
  - {name: g3, type: gauge, position: [5.5]}
  - {name: g4, type: gauge, position: [6.0]}
