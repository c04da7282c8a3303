# Couette flow with temperature-dependent viscosity: the lower plate (y = 0) held at
#   T1 = 300 K, the upper (y = L) at T2 = 400 K and moving at V; Arrhenius viscosity
#   mu = mu_ref exp(T_a (1/T - 1/T_ref)), mu_ref = 1e-3 Pa s at T_ref = 350 K,
#   T_a = 2000 K (2.59e-3 Pa s at the cold plate, 0.49e-3 at the hot one). The
#   temperature is linear at steady state; the body starts on that line
#   (initial.temperature), and the held walls keep it. Steady velocity
#   u(y) = V int_0^y dy' / mu(T) / int_0^L dy' / mu(T)
#   (tests/validation/analytic.py arrhenius_couette_velocity).
# Gap L = 1e-3 m, V = 2.5e-5 m/s, rho = 1000 kg/m^3, k = 1e-4 W/m/K, c = 1000 J/kg/K
#   (alpha = 1e-10 m^2/s: the conduction step limit stays far above the viscous one).
# Periodic in x; sound speed 100 V; no artificial viscosity, no density diffusion.
# Resolution: spacing 5e-5 (20 particles across, default suite), 2.5e-5 (40, validate.py).
# Kernel: the defaults (Wendland C2 at h = 1.5 dx, Morris' viscous term), as the
#   Poiseuille validation (its header says why). Measured at 20 across: 0.16 % of V.
# Expected runtime: about 10 s (20 across), a few minutes (40), to t = 1 s.
# Look at: velocity, temperature and viscosity against y.
name: arrhenius_couette
description: Couette flow between plates at 300 K and 400 K, Arrhenius viscosity
dimensions: 2
domain:
  min: [0.0, -4.0e-4]
  max: [1.0e-3, 1.4e-3]
  periodic: [true, false]
particles:
  spacing: 5.0e-5
gravity: [0.0, 0.0]
materials:
  oil:
    type: fluid
    density: 1000.0
    viscosity: {law: arrhenius, reference: 1.0e-3, reference_temperature: 350.0, activation_temperature: 2000.0}
    sound_speed: 2.5e-3
    thermal: {conductivity: 1.0e-4, specific_heat: 1000.0}
bodies:
  - name: oil
    role: fluid
    material: oil
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    initial: {temperature: "300 + 1.0e5 * y"}
  - name: bottom
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x", "+y"]
    thermal: {temperature: 300.0}
  - name: top
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x", "-y"]
    motion: {type: linear, velocity: [2.5e-5, 0.0]}
    thermal: {temperature: 400.0}
time:
  end: 1.0
output:
  interval: 0.1
  fields: [velocity, temperature, viscosity]
numerics:
  artificial_viscosity: 0.0
  density_diffusion: 0.0
