# A light box rises and a dense one sinks (issue 15 validation 4): two 0.2 m x 0.2 m
# boxes released under 0.8 m of water, one of density 500 (it rises and floats at a
# draft of 0.1 m) and one of 2000 (it sinks to the floor and stays there, its particles
# never through the floor's surface).
name: floating_sink
dimensions: 2
domain:
  min: [-0.1, -0.1]
  max: [1.7, 1.3]
particles:
  spacing: 0.02
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 40.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [1.6, 0.8]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.6, 1.2]}
    open_faces: ["+y"]
  - name: light
    role: rigid
    shape: {type: box, min: [0.3, 0.2], max: [0.5, 0.4]}
    density: 500.0
  - name: dense
    role: rigid
    shape: {type: box, min: [1.1, 0.4], max: [1.3, 0.6]}
    density: 2000.0
output:
  interval: 0.1
time:
  end: 2.5
probes:
  - {name: light, type: body, body: light, interval: 0.01}
  - {name: dense, type: body, body: dense, interval: 0.01}
  - {name: level, type: gauge, position: [0.8], interval: 0.01}
