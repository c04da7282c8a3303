# Solitary wave flume: one solitary wave from Goring's piston, in a flume long enough
#   that the run ends before the reflection of the end wall comes back.
# Reproduces: issue 15, the solitary paddle (Goring, "Tsunamis: the propagation of long
#   waves onto a shelf", Report KH-R-38, Caltech (1978), ch. 3): h = 0.5 m, H = 0.1 m
#   (H/h = 0.2); first-order theory eta = H sech^2(k (x - c t)), k = sqrt(3 H / (4 h^3))
#   = 0.7746 1/m, c = sqrt(g (h + H)) = 2.4261 m/s; stroke S = sqrt(16 H h / 3)
#   = 0.5164 m, the crest passes the paddle's mid-stroke at T_0 = 2.313 s.
# Flume: water 0 <= x <= 12 m (24 h); paddle at x = 0 (a wall box behind the water,
#   moving along +x); gauges g0-g3 at 2, 4, 6 and 8 m (4 to 16 depths). No damping
#   zone: the run ends at 6.5 s, when the crest is ~2.3 m past g3, before the front of
#   the wave (1 % of H, 3.9 m ahead of the crest) has come back from the end wall
#   (~7.2 s at g3).
# Measured (tests/validation/wave_bench.py, run_solitary): the crest's arrival time and
#   height at each gauge (a quadratic through the samples above 90 % of the peak); the
#   celerity from a linear fit of arrival time against x (within 3 % of c), the crest
#   height at g0 (within 10 % of H).
# Scheme: as piston_flume.yaml: sound_speed 20 m/s (8 sqrt(g (h + H))), smoothing_ratio
#   2.0 and artificial viscosity off.
# Resolution: spacing 0.05 m (10 particles in the depth, H = 2 dx) in the default suite
#   (15 s at 1 thread); 0.025 m in scripts/validate.py (98 s).
# Measured at 0.05 m: c = 2.423 m/s, 0.13 % below sqrt(g (h + H)); crests 0.1030,
#   0.1024, 0.1018, 0.1011 m at 2, 4, 6, 8 m (3.0 % high at g0). At 0.025 m: c = 2.423
#   m/s (0.11 % low); crests 0.1009, 0.1006, 0.1003, 0.0999 m (0.9 % high at g0). The
#   celerity passes at both; the crest height too.
name: solitary_flume
description: One solitary wave from Goring's piston paddle
dimensions: 2
domain:
  min: [-0.5, -0.2]
  max: [12.2, 1.0]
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
    shape: {type: box, min: [0.0, 0.0], max: [12.0, 0.5]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.4, 0.0], max: [12.0, 0.8]}
    open_faces: ["+y"]
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [0.0, 0.8]}
    fluid_side: outside
    motion: {type: wave_paddle, kind: solitary, height: 0.1, depth: 0.5}
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 6.5
output:
  interval: 0.5
probes:
  - {name: g0, type: gauge, position: [2.0]}
  - {name: g1, type: gauge, position: [4.0]}
  - {name: g2, type: gauge, position: [6.0]}
  - {name: g3, type: gauge, position: [8.0]}
