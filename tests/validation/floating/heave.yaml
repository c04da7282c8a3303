# Heave of a floating box (issue 15 validation 3; VALIDATION.md section 10): a 0.5 m x
# 0.5 m box of density 800 (equilibrium draft d = 0.4 m, T0 = 2 pi sqrt(d / g) =
# 1.2687 s, the hydrostatic period without added mass) in 1 m of water, released with its
# bottom 20 % of d (0.08 m) above equilibrium. Its heave period must be at least T0 and
# within 30 % of it (added mass lengthens it). A deep box: a shallow one's added mass
# in 2D is larger than its own mass (a 0.3 x 0.2 box, d = 0.1 m, as box.yaml's was,
# heaves at 1.0 s, 1.58 T0).
name: floating_heave
dimensions: 2
domain:
  min: [-0.1, -0.1]
  max: [2.6, 1.8]
particles:
  spacing: 0.025
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 40.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [2.5, 1.0]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [2.5, 1.7]}
    open_faces: ["+y"]
  - name: box
    role: rigid
    shape: {type: box, min: [1.0, 0.68], max: [1.5, 1.18]}
    density: 800.0
    constraints: {fixed: [x, rotation]}   # heave only, as in a heave-decay test
output:
  interval: 0.1
time:
  end: 2.5
probes:
  - {name: box, type: body, body: box, interval: 0.005}
  - {name: level, type: gauge, position: [0.25], interval: 0.005}
