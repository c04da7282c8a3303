# Grains in water restart bit for bit (tests/regression/test_restart_grains.py): 60
#   glass grains of 3 mm placed at random in the lower half of a small tank of water
#   fall onto the floor and onto each other (contact springs kept across the restart).
name: grains_restart
dimensions: 3
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.03, 0.03, 0.04]
particles:
  spacing: 0.0025
gravity: [0.0, 0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 5.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e6, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.4}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.02, 0.02, 0.02]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.02, 0.02, 0.03]}
    open_faces: ["+z"]
  - name: grains
    role: grains
    material: glass
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.02, 0.02, 0.012]}
    count: 60
    diameter: 0.003
    seed: 5
time:
  end: 0.1
output:
  interval: 0.01
probes:
  - {name: totals, type: totals, interval: 0.005}
