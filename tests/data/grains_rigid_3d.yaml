# A grain strikes a free box in air (tests/unit/test_grains.py, tests/regression/
#   test_restart_grains.py): a 3 mm glass grain thrown at 0.5 m/s, slanting, onto the
#   top face of a 12 x 12 x 6 mm box of density 500 off its centre, gravity off, no
#   fluid. The grain rebounds and the box takes the opposite impulse: their total
#   linear and angular momentum stay as they were. Runs in seconds.
name: grains_rigid
dimensions: 3
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.025, 0.025, 0.02]
particles:
  spacing: 0.001
gravity: [0.0, 0.0, 0.0]
materials:
  air: {type: fluid, density: 1.2, viscosity: 1.8e-5, sound_speed: 5.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e6, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.4}
bodies:
  - name: box
    role: rigid
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.012, 0.012, 0.006]}
    density: 500.0
  - name: grain
    role: grains
    material: glass
    shape: {type: box, min: [0.0074, 0.0064, 0.0079], max: [0.0106, 0.0096, 0.0111]}
    count: 1
    diameter: 0.003
    seed: 1
    initial: {velocity: [0.05, 0.02, -0.5]}
time:
  end: 0.01
output:
  interval: 0.005
