# Bubbles meeting walls and grains restart bit for bit
#   (tests/regression/test_restart_bubbles.py): a small 2D tank whose sparger, across
#   most of the floor, sends bubbles into 30 slowly sinking beads of 4 mm and under a
#   wall block (a lid) held in the water, where they bounce and then rest.
name: bubbles_grains_restart
dimensions: 2
domain: {min: [-0.03, -0.03], max: [0.13, 0.15]}
particles: {spacing: 0.005}
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 998.2, viscosity: 1.002e-3, sound_speed: 10.0}
  beads: {type: grain, density: 1100.0, youngs_modulus: 1.0e6, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.3}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.08]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.12]}
    open_faces: ["+y"]
  - name: lid
    role: wall
    shape: {type: box, min: [0.06, 0.05], max: [0.09, 0.06]}
    fluid_side: outside
  - name: beads
    role: grains
    material: beads
    shape: {type: box, min: [0.01, 0.03], max: [0.05, 0.06]}
    count: 30
    diameter: 0.004
    seed: 2
bubbles:
  gas: {density: 1.2, surface_tension: 0.0728}
  emitters:
    - {name: sparger, region: {type: box, min: [0.02, 0.005], max: [0.085, 0.015]},
       rate: 2000.0, diameter: 2.0e-3}
  seed: 3
time:
  end: 0.2
output:
  interval: 0.02
probes:
  - {name: totals, type: totals, interval: 0.01}
