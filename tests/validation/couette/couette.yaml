# Start-up Couette flow: the upper plate moves at v0 from t = 0, the lower one rests.
# Reproduces: Morris, Fox & Zhu, JCP 136 (1997) 214, fig. 3: gap L = 1e-3 m,
#   nu = 1e-6 m^2/s, rho = 1000 kg/m^3, v0 = 2.5e-5 m/s (Re = 0.025); series solution in
#   VALIDATION.md section 4 (tests/validation/analytic.py).
# Periodic in x (period 1e-3 m, three supports of the kernel below). Sound speed 100 v0. No artificial viscosity, no density
#   diffusion. The moving plate travels 1.25e-5 m (a quarter spacing) by t = 0.5 s.
# Resolution: spacing 5e-5 (20 particles across the gap, default suite), 2.5e-5 (40,
#   validate.py).
# Kernel: the defaults (Wendland C2 at h = 1.5 dx, Morris' viscous term), as the
#   Poiseuille validation (its header says why). Measured, worst error / v_max: 0.29 %
#   at 20 across, 0.34 % at 40 (0.85 % at 20 across and h = 1.3 dx).
# Expected runtime: about 5 s (20), about a minute (40), to t = 0.5 s.
# Look at: the point probes centre_* (y = L/2) and quarter_* (y = L/4), averaged over x.
name: couette
description: Start-up Couette flow (Morris et al. 1997)
dimensions: 2
domain:
  min: [0.0, -4.0e-4]
  max: [1.0e-3, 1.4e-3]
  periodic: [true, false]
particles:
  spacing: 5.0e-5
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 2.5e-3
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
  - name: bottom
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x", "+y"]
  - name: top
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x", "-y"]
    motion: {type: linear, velocity: [2.5e-5, 0.0]}
time:
  end: 0.5
  cfl: 0.25
output:
  interval: 0.05
probes:
  - {name: centre_1, type: point, position: [0.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_2, type: point, position: [1.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_3, type: point, position: [2.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_4, type: point, position: [3.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_5, type: point, position: [4.5e-4, 5.0e-4], fields: [velocity]}
  - {name: quarter_1, type: point, position: [0.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_2, type: point, position: [1.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_3, type: point, position: [2.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_4, type: point, position: [3.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_5, type: point, position: [4.5e-4, 2.5e-4], fields: [velocity]}
numerics:
  artificial_viscosity: 0.0
  density_diffusion: 0.0
