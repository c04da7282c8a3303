# Conservation: a fully periodic box of fluid with random velocities, no walls, no
# gravity. The pair terms are antisymmetric, so total momentum stays at its initial
# value to round-off, and no particle can leave, so the total mass is exactly constant.
# The random velocities (0.1 c_s) are set by the test (tests/validation/conservation).
# Every pair term is on: pressure, Cleary viscosity, artificial viscosity, delta-SPH.
# Expected runtime: a second (100 steps, 400 particles).
name: periodic_box
description: Momentum and mass conservation in a periodic box
dimensions: 2
domain:
  min: [0.0, 0.0]
  max: [1.0, 1.0]
  periodic: [true, true]
particles:
  spacing: 0.05
  kernel: wendland_c2
materials:
  fluid:
    type: fluid
    density: 1.0
    viscosity: 0.01
    sound_speed: 10.0
bodies:
  - name: box
    role: fluid
    material: fluid
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.0]}
time:
  end: 1.0
  cfl: 0.25
output:
  interval: 0.1
numerics:
  artificial_viscosity: 0.1
  density_diffusion: 0.1
