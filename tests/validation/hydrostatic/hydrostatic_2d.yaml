# Hydrostatic tank, 2D: water at rest in a closed-bottom tank under gravity.
# Reproduces: p(z) = rho0 g (H - z) (VALIDATION.md section 3), set-up of Adami, Hu &
#   Adams, JCP 231 (2012) sec. 6 as in pypr/pysph pysph/examples/hydrostatic_tank.py:
#   tank 2.0 x 1.0, depth H = 0.9, g = 1 (non-dimensional), rho0 = 1000,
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
# Here gamma = 7 (sphcli default Tait) and dynamic-particle walls (default).
# Resolution: spacing 0.05 (18 layers, default suite), 0.02 (45 layers, validate.py).
# Expected runtime: a few seconds (0.05), about 15 s (0.02).
# Look at: the point probes p_mid (depth 0.45) and p_low (depth 0.75).
name: hydrostatic_2d
description: Hydrostatic tank (Adami et al. 2012), 2D
dimensions: 2
domain:
  min: [-0.2, -0.2]
  max: [2.2, 1.2]
particles:
  spacing: 0.05
  kernel: wendland_c2
gravity: [0.0, -1.0]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0         # nu = 1e-3: damps the settling waves, no effect at rest
    sound_speed: 9.4868    # 10 sqrt(g H)
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [2.0, 0.9]}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [2.0, 1.0]}
    open_faces: ["+y"]
time:
  end: 3.0
  cfl: 0.25
output:
  interval: 0.1
probes:
  - {name: p_mid, type: point, position: [1.0, 0.45], fields: [pressure]}
  - {name: p_low, type: point, position: [1.0, 0.15], fields: [pressure]}
  - {name: totals, type: totals}
numerics:
  gravity_ramp: 1.0
