# Two rigid boxes collide head-on in empty space (issue 15: body-body contact): two
# 0.2 m x 0.2 m boxes of density 1000 (40 kg per metre each) 0.2 m apart close at
# 1 m/s each, with no gravity and no fluid. The contact (physics/rigid.py) pushes each
# body's particles away from the other's faces and applies the opposite force to the
# other body at the same point, so the total momentum stays zero to round-off; the
# boxes must not pass into each other and must part again.
name: box_collision
dimensions: 2
domain:
  min: [-1.0, -0.5]
  max: [2.0, 0.5]
particles:
  spacing: 0.02
gravity: [0.0, 0.0]
materials:
  air: {type: fluid, density: 1.2, viscosity: 1.8e-5, sound_speed: 20.0}
bodies:
  - name: left
    role: rigid
    shape: {type: box, min: [0.2, -0.1], max: [0.4, 0.1]}
    density: 1000.0
    initial: {velocity: [1.0, 0.0]}
  - name: right
    role: rigid
    shape: {type: box, min: [0.6, -0.1], max: [0.8, 0.1]}
    density: 1000.0
    initial: {velocity: [-1.0, 0.0]}
time:
  end: 0.3
output:
  interval: 0.05
probes:
  - {name: left, type: body, body: left, interval: 0.002}
  - {name: right, type: body, body: right, interval: 0.002}
