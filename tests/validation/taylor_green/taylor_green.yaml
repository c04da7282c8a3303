# Taylor-Green vortex: decaying periodic vortices in a 1 x 1 box, Re = U L / nu = 100.
# Reproduces: the exact solution u = -U e^{bt} cos(2 pi x) sin(2 pi y),
#   v = U e^{bt} sin(2 pi x) cos(2 pi y), b = -8 pi^2 nu (VALIDATION.md section 5; set-up of
#   pypr/pysph pysph/examples/taylor_green.py: L = 1, U = 1, rho0 = 1, c0 = 10 U, nx = 50).
#   Kinetic energy decays as exp(-16 pi^2 nu t) (rate 1.579 1/s).
# Starts from p = 0 (no initial pressure field: the case format has no initial pressure),
#   so a small acoustic transient rides on the decay. No artificial viscosity.
# Resolution: nx = 50 (spacing 0.02, default suite), nx = 100 (validate.py).
# Expected runtime: about 10 s (nx = 50) to t = 1; a minute (nx = 100) to t = 2.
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
  smoothing_ratio: 1.3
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
  # vortex's strain and E_k decays 2.7x too fast; with it, 8 % too fast.
  shifting: 6.0
