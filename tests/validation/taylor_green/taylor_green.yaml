# Taylor-Green vortex: decaying periodic vortices in a 1 x 1 box, Re = U L / nu = 100.
# Reproduces: the exact solution u = -U e^{bt} cos(2 pi x) sin(2 pi y),
#   v = U e^{bt} sin(2 pi x) cos(2 pi y), p = -(rho U^2 / 4) e^{2bt} (cos 4 pi x + cos 4 pi y),
#   b = -8 pi^2 nu (VALIDATION.md section 5; set-up of pypr/pysph
#   pysph/examples/taylor_green.py: L = 1, U = 1, rho0 = 1, c0 = 10 U, nx = 50).
#   Kinetic energy decays as exp(-16 pi^2 nu t) (rate 1.579 1/s).
# Starts from the velocity field alone (uniform pressure, as issue 11 asks): the pressure
#   field builds up in the first acoustic periods (L / c0 = 0.1 s). No artificial
#   viscosity.
# Scheme: the defaults (Wendland C2 at h = 1.5 dx, Morris' viscous term, particle
#   shifting A = 6), artificial viscosity off. Without shifting (numerics.shifting: 0)
#   the square lattice clumps under the vortex's strain and E_k decays 128 % too fast.
#   Measured E_k decay-rate errors: nx = 50 to t = 1 +0.10 %; nx = 100 to t = 2
#   -0.41 %. With A = 4: +1.8 % (nx = 50); A = 2: +13 %. Shifting by each particle's own
#   speed (A h |v_a| dt, as DualSPHysics does) instead of the largest: E_k/E_k0 at t = 1
#   0.1854 against 0.2062 (nx = 50), as the stagnation points, where the strain
#   clumps the lattice, are then not shifted. Cleary's term at 1.5 dx -1.8 % and
#   -2.6 %.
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
output:
  interval: 0.1
probes:
  - {name: totals, type: totals, interval: 0.02}
numerics:
  artificial_viscosity: 0.0
