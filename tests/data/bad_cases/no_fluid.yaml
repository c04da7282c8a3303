# expect: bodies: nothing moves
name: good_case
description: test fixture
dimensions: 2
domain: {min: [-0.1, -0.1], max: [1.1, 1.1]}
particles: {spacing: 0.02, smoothing_ratio: 1.3, kernel: wendland_c2}
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 20.0}
  oil: {type: fluid, density: 900.0, viscosity: 1e-1, reference_velocity: 2.0, eos: {gamma: 7}}
bodies:
  - {name: tank, role: wall, shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.0]}}
time: {end: 0.1, cfl: 0.25, dt_max: 1.0e-3}
output: {interval: 0.02}
probes:
  - {name: front, type: extent, material: oil, axis: x, interval: 0.002}
  - {name: p_wall, type: point, position: [1.0, 0.01], fields: [pressure]}
  - {name: h_mid, type: gauge, position: [0.5], interval: 0.002}
  - {name: paddle_motion, type: body, body: paddle}
  - {name: all, type: totals}
checkpoint: {interval: 0.05}
