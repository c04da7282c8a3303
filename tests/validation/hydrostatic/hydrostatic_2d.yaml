# Hydrostatic tank, 2D: water at rest in a closed-bottom tank under gravity.
# Reproduces: p(z) = rho0 g (H - z) (VALIDATION.md section 3), set-up of Adami, Hu &
#   Adams, JCP 231 (2012) sec. 6 as in pypr/pysph pysph/examples/hydrostatic_tank.py:
#   tank 2.0 x 1.0, depth H = 0.9, g = 1 (non-dimensional), rho0 = 1000,
#   c0 = 10 sqrt(g H), gravity ramped in over 1.0, measured at t = 2.0.
# Here gamma = 7 (sphcli default Tait) and dynamic-particle walls (default).
# Resolution: spacing 0.05 (18 layers, default suite), 0.02 (45 layers, validate.py).
# Expected runtime: a few seconds (0.05), about a minute (0.02).
# Look at: the point probes p_mid (depth 0.45) and p_low (depth 0.75).
name: hydrostatic_2d
description: Hydrostatic tank (Adami et al. 2012), 2D
dimensions: 2
domain:
  min: [-0.2, -0.2]
  max: [2.2, 1.2]
particles:
  spacing: 0.05
  smoothing_ratio: 1.3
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
  end: 2.0
  cfl: 0.25
output:
  interval: 0.1
probes:
  - {name: p_mid, type: point, position: [1.0, 0.45], fields: [pressure]}
  - {name: p_low, type: point, position: [1.0, 0.15], fields: [pressure]}
  - {name: totals, type: totals}
numerics:
  gravity_ramp: 1.0
