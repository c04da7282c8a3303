# Steady plane channel flow of a Bingham fluid (Papanastasiou-regularised) driven by a
#   body force G = rho g: the stress is G |y - H|, so a plug of half-width
#   y0 = tau_y / G moves at G (H - y0)^2 / (2 mu_p) between sheared layers
#   u(y) = G / (2 mu_p) [(H - y0)^2 - (|y - H| - y0)^2] (tests/validation/analytic.py
#   bingham_channel_velocity; walls at y = 0 and 2H).
# Gap 2H = 1e-3 m, rho = 1000 kg/m^3, mu_p = 1e-3 Pa s, g = 2e-4 m/s^2 (G = 0.2 Pa/m),
#   tau_y = 2e-5 Pa: y0 = 0.2 H = 1e-4 m, plug velocity 1.6e-5 m/s, wall shear rate
#   0.08 1/s.
# Regularisation m = 2500 s: the regularised fluid shears at 1 % of the wall's rate where
#   its stress is tau_y (1 - exp(-0.01 m gdot_w)) + 0.01 mu_p gdot_w = 0.905 tau_y,
#   0.095 y0 inside the ideal yield surface (the exact regularised profile by quadrature
#   agrees), within the check's tolerance at the resolutions run (one spacing: 0.5 y0 at
#   20 across, 0.25 y0 at 40); m = 1000 s puts it 0.41 y0 inside, 4000 s on it. The
#   regularisation makes the plug 0.25 % fast. The plug's viscosity mu_p + tau_y m =
#   0.051 Pa s sets the viscous step, 51 times below that of the Newtonian channel.
# Periodic in x; sound speed 2.5e-3 m/s (Mach 0.006); no artificial viscosity, no
#   density diffusion.
# Resolution: spacing 5e-5 (20 particles across, default suite), 2.5e-5 (40, validate.py).
# Kernel: the defaults (Wendland C2 at h = 1.5 dx, Morris' viscous term), as the
#   Poiseuille validation (its header says why).
# Expected runtime: about a minute (20 across), about 11 minutes (40), to t = 0.6 s, on
#   one core (measured 45 s and 637 s).
# Look at: velocity, shear_rate and viscosity against y.
name: bingham_channel
description: Bingham fluid in a channel driven by a body force (plug flow)
dimensions: 2
domain:
  min: [0.0, -4.0e-4]
  max: [1.0e-3, 1.4e-3]
  periodic: [true, false]
particles:
  spacing: 5.0e-5
gravity: [2.0e-4, 0.0]
materials:
  slurry:
    type: fluid
    density: 1000.0
    viscosity: {law: bingham, plastic_viscosity: 1.0e-3, yield_stress: 2.0e-5, regularisation: 2500.0}
    sound_speed: 2.5e-3
bodies:
  - name: slurry
    role: fluid
    material: slurry
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
  - name: plates
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x"]
time:
  end: 0.6
output:
  interval: 0.05
  fields: [velocity, viscosity, shear_rate]
numerics:
  artificial_viscosity: 0.0
  density_diffusion: 0.0
