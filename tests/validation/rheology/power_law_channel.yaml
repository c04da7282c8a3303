# Steady plane channel flow of a power-law fluid, mu = K gdot^(n - 1), driven by a body
#   force: the stress is G |y - H| whatever the rheology (G = rho g), so
#   u(y) = n / (n + 1) (G / K)^(1/n) [H^((n+1)/n) - |y - H|^((n+1)/n)]
#   (tests/validation/analytic.py power_law_channel_velocity; walls at y = 0 and 2H).
# Gap 2H = 1e-3 m, rho = 1000 kg/m^3; this file is the shear-thinning n = 0.5 case
#   (K = 3.9e-4 Pa s^0.5, g = 3e-4 m/s^2: wall shear rate 0.15 1/s, wall viscosity 1e-3
#   Pa s, u_max = 2.5e-5 m/s); the test sets n = 1.5 with K = 3.46e-3, g = 1.667e-4 for the
#   shear-thickening case (same wall viscosity and u_max). Where the shear rate vanishes
#   (the centre line) the n < 1 law diverges: `max` = 5e-3 Pa s caps it in a core of
#   |y - H| < 0.2 H, and the profile is compared outside that core.
# Periodic in x; sound speed 100 u_max; no artificial viscosity, no density diffusion.
# Resolution: spacing 5e-5 (20 particles across, default suite), 2.5e-5 (40, validate.py).
# Kernel: the defaults (Wendland C2 at h = 1.5 dx, Morris' viscous term), as the
#   Poiseuille validation (its header says why). Measured at 20 across: 1.3 % of u_max
#   (4.4 % with Morris' term and the quintic spline at h = 2 dx); n = 1.5 at 40 across:
#   0.74 %.
# Expected runtime: about 20 s (20 across), a few minutes (40), to t = 1.5 s.
# Look at: velocity and viscosity against y.
name: power_law_channel
description: Power-law fluid in a channel driven by a body force (n = 0.5)
dimensions: 2
domain:
  min: [0.0, -4.0e-4]
  max: [1.0e-3, 1.4e-3]
  periodic: [true, false]
particles:
  spacing: 5.0e-5
gravity: [3.0e-4, 0.0]
materials:
  paste:
    type: fluid
    density: 1000.0
    viscosity: {law: power_law, consistency: 3.9e-4, index: 0.5, max: 5.0e-3}
    sound_speed: 2.5e-3
bodies:
  - name: paste
    role: fluid
    material: paste
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
  - name: plates
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x"]
time:
  end: 1.5
output:
  interval: 0.1
  fields: [velocity, viscosity, shear_rate]
numerics:
  artificial_viscosity: 0.0
  density_diffusion: 0.0
