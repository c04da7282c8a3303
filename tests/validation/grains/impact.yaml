# Grain-wall normal impact and grain-grain head-on collision (issue 16 validation 3):
#   a 4 mm grain falls onto the floor of a box at 0.5 m/s (no gravity: the speed it
#   hits with is the speed it starts with) and rebounds at e times that, within 2 %;
#   two equal grains meet head on at 0.3 and -0.2 m/s and part with their momentum exact (to
#   round-off) and their relative speed e times what it was.
# No fluid moves here (the water material only gives the case a sound speed); the
#   grains' contact law is the material's (hertz_mindlin; --set
#   materials.glass.contact=linear for the spring-dashpot).
# Expected runtime: a few seconds (grains_bench.run_impact).
name: grain_impact
dimensions: 3
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.05, 0.03, 0.04]
particles:
  spacing: 0.002
gravity: [0.0, 0.0, 0.0]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 10.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.3}
bodies:
  - name: box
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.04, 0.02, 0.03]}
  - name: faller
    role: grains
    material: glass
    shape: {type: sphere, center: [0.01, 0.01, 0.0045], radius: 0.00201}
    count: 1
    diameter: 0.004
    initial: {velocity: [0.0, 0.0, -0.5]}
  - name: left
    role: grains
    material: glass
    shape: {type: sphere, center: [0.025, 0.01, 0.015], radius: 0.00201}
    count: 1
    diameter: 0.004
    initial: {velocity: [0.3, 0.0, 0.0]}
  - name: right
    role: grains
    material: glass
    shape: {type: sphere, center: [0.0302, 0.01, 0.015], radius: 0.00201}
    count: 1
    diameter: 0.004
    initial: {velocity: [-0.2, 0.0, 0.0]}
time:
  end: 0.006
  dt_max: 1.0e-4
output:
  interval: 0.001
