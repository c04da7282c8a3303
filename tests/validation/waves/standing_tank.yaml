# Standing wave in a periodic tank: the dispersion and the dissipation of the scheme's
#   gravity waves, with no paddle, beach or gauge in the way.
# Reproduces: issue 15 validation 1's linear dispersion (VALIDATION.md section 9) as a
#   period: one wavelength of the piston's wave, h = 0.5 m, L = 2.8265 m (periodic in
#   x), k = 2.22298 1/m, kh = 1.1115, omega = sqrt(g k tanh(k h)) = 4.1888 1/s,
#   T = 1.5000 s.
# Run (tests/validation/wave_bench.py, run_standing): the tank settles at rest for 5 s
#   (the lattice's hydrostatic start is not at rest: within a period its particle noise
#   holds 16 % of the wave's energy, 41 % with shifting off, when the column also sinks
#   1.3 mm), then the particles take the velocity of the linear standing wave
#   eta = A cos(kx) sin(omega t), A = 0.05 m, from the settled surface:
#   u = -A omega cosh(k z) / sinh(k h) sin(kx),
#   w = A omega sinh(k z) / sinh(k h) cos(kx), z above the bed. The kinetic energy then
#   peaks twice a period; the period is twice the mean spacing of its peaks over 10
#   periods, the decay rate gamma of the amplitude from a fit of
#   log(peak) = c - 2 gamma t.
# Scheme: the defaults, the material's sound_speed 20 m/s (9 sqrt(g h)), and the
#   artificial viscosity off as in the flumes (piston_flume.yaml's header).
# Resolution: spacing 0.05 m (10 particles in the depth, A = 1 dx) in the default
#   suite; 0.025 m in scripts/validate.py.
name: standing_tank
description: A linear standing wave in a periodic tank
dimensions: 2
domain:
  min: [0.0, -0.2]
  max: [2.8265, 1.0]
  periodic: [true, false]
particles:
  spacing: 0.05
gravity: [0.0, -9.81]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 20.0
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [2.8265, 0.5]}
    initial: {hydrostatic: true}
  - name: floor
    role: wall
    shape: {type: box, min: [0.0, -0.2], max: [2.8265, 0.0]}
    fluid_side: outside
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 20.0
output:
  interval: 100.0
