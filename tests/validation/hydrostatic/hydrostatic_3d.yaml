# Hydrostatic tank, 3D: water at rest in a box tank under gravity.
# Reproduces: p(z) = rho0 g (H - z) (VALIDATION.md section 3); the 2D Adami et al. (2012)
#   set-up made 3D and coarse: tank 1.0 x 0.5 x 1.0, depth H = 0.9, g = 1, rho0 = 1000,
#   c0 = 10 sqrt(g H), gravity ramped in over 1.0, run to t = 3.0; the pressure is the
#   probe's mean over t in (2, 3], since the column still rings acoustically (period
#   about 4 H / c0 = 0.38) after the ramp.
# Smoothing length h = 1.5 dx (the default; 1.3 before session 11): on a square lattice the Wendland C2
#   gradient reads a linear field at M = 0.974 of its slope at 1.3 dx (2D; 0.979 in 3D)
#   and within 0.3 % of it at 1.5 dx (tests/unit/test_kernels.py). A column at rest
#   balances gravity with the discrete gradient, so its pressure gradient is rho g / M:
#   at 1.3 dx and dx = 0.02 the probes read +1.7 % and +2.4 % at t = 2, and the square
#   lattice also drifts into slow sliding motion there (rms speed 0.3 % of sqrt(g H)
#   over t in (1, 2], 0.7 % over (2, 3]); at 1.5 dx it is 0.07 % and 0.15 %.
# Resolution: spacing 0.05 (20 x 10 x 18 fluid particles, default suite), 0.025
#   (40 x 20 x 36, validate.py).
# Expected runtime: about 20 s (0.05), 5 minutes (0.025) on 2 cores.
# Look at: the point probes p_mid (depth 0.45) and p_low (depth 0.75).
name: hydrostatic_3d
description: Hydrostatic tank, 3D
dimensions: 3
domain:
  min: [-0.2, -0.2, -0.2]
  max: [1.2, 0.7, 1.2]
particles:
  spacing: 0.05
  kernel: wendland_c2
gravity: [0.0, 0.0, -1.0]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0
    sound_speed: 9.4868
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [1.0, 0.5, 0.9]}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [1.0, 0.5, 1.0]}
    open_faces: ["+z"]
time:
  end: 3.0
  cfl: 0.25
output:
  interval: 0.1
probes:
  - {name: p_mid, type: point, position: [0.5, 0.25, 0.45], fields: [pressure]}
  - {name: p_low, type: point, position: [0.5, 0.25, 0.15], fields: [pressure]}
  - {name: totals, type: totals}
numerics:
  gravity_ramp: 1.0
