# Floating box (issue 15 validations 3 and 4; VALIDATION.md section 10): a 0.3 m x 0.2 m
# box of density 500 in 0.5 m of still water, its bottom at the equilibrium draft
# d = (rho_b / rho_w) D = 0.1 m. Archimedes: the draft stays d; released 20 % of d
# higher, it heaves with a period at least T0 = 2 pi sqrt(d / g) = 0.6344 s (the
# hydrostatic period without added mass) and within 30 % of it.
name: floating_box
dimensions: 2
domain:
  min: [-0.1, -0.1]
  max: [1.3, 1.0]
particles:
  spacing: 0.01
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 30.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [1.2, 0.5]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.2, 0.9]}
    open_faces: ["+y"]
  - name: box
    role: rigid
    shape: {type: box, min: [0.45, 0.4], max: [0.75, 0.6]}
    density: 500.0
time:
  end: 2.0
output:
  interval: 0.05
probes:
  - {name: box, type: body, body: box, interval: 0.005}
  - {name: level, type: gauge, position: [0.15], interval: 0.005}
