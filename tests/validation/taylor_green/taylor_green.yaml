# Taylor-Green vortex: decaying periodic vortices in a 1 x 1 box, Re = U L / nu = 100.
# Reproduces: the exact solution u = -U e^{bt} cos(2 pi x) sin(2 pi y),
#   v = U e^{bt} sin(2 pi x) cos(2 pi y), p = -(rho U^2 / 4) e^{2bt} (cos 4 pi x + cos 4 pi y),
#   b = -8 pi^2 nu (VALIDATION.md section 5; set-up of pypr/pysph
#   pysph/examples/taylor_green.py: L = 1, U = 1, rho0 = 1, c0 = 10 U, nx = 50).
#   Kinetic energy decays as exp(-16 pi^2 nu t) (rate 1.579 1/s).
# Starts from the velocity field alone (uniform pressure, as issue 11 asks): the pressure
#   field builds up in the first acoustic periods (L / c0 = 0.1 s). No artificial
#   viscosity.
# Smoothing length: the default h = 1.5 dx (Wendland C2, support 3 dx), with the default
#   (Morris) viscous term: at 1.3 dx (about 21 neighbours) the vortex mode decays too
#   fast and does not converge with resolution. Measured E_k decay-rate errors (shifting 6):
#     Morris term, no initial pressure: nx = 50 to t = 1 +0.29 % at 1.5 dx (+10.7 % at
#       1.3 dx from the exact pressure); nx = 100 to t = 2 -0.41 % (-0.49 % from the
#       exact pressure)
#     Cleary's term, exact initial pressure, nx = 50: 1.3 dx +8.8 %, 1.5 dx -1.8 %,
#       2 dx -1.3 %; nx = 100: 1.3 dx +27 %, 1.5 dx -2.6 %, 2 dx -2.3 %
# Resolution: nx = 50 (spacing 0.02, default suite), nx = 100 (validate.py).
# Expected runtime: about 5 s (nx = 50) to t = 1; a minute (nx = 100) to t = 2.
# Look at: totals.kinetic_energy against exp(-1.579 t).
name: taylor_green
description: Taylor-Green vortex, Re = 100
dimensions: 2
domain:
  min: [0.0, 0.0]
  max: [1.0, 1.0]
  periodic: [true, true]
particles:
  spacing: 0.02
  kernel: wendland_c2
materials:
  fluid:
    type: fluid
    density: 1.0
    viscosity: 0.01          # nu = 0.01, Re = 100
    sound_speed: 10.0
bodies:
  - name: vortex
    role: fluid
    material: fluid
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.0]}
    initial:
      velocity: ["-cos(2*pi*x)*sin(2*pi*y)", "sin(2*pi*x)*cos(2*pi*y)"]
time:
  end: 1.0
  cfl: 0.25
output:
  interval: 0.1
probes:
  - {name: totals, type: totals, interval: 0.02}
numerics:
  artificial_viscosity: 0.0
  # Particle shifting (Lind et al. 2012, with the anti-clumping factor of Sun et al.
  # 2017) at the top of Lind's range: without it the square lattice clumps under the
  # vortex's strain (measured with Cleary's term at h = 2 dx: E_k decays 1.9x too fast
  # to t = 1; with A = 2, 17 % too fast; A = 4, 2 % too fast; A = 6, 1.3 % too slow;
  # at h = 1.5 dx without shifting +128 %).
  shifting: 6.0
