# Floating box (issue 15 validation 3, the draft; VALIDATION.md section 10): a 0.4 m x
# 0.2 m box of density 500 in 0.5 m of still water, its bottom at the equilibrium
# draft d = (rho_b / rho_w) D = 0.1 m. Archimedes: the draft stays d, whatever the
# box's width.
# Width: 0.4 m, not VALIDATION.md's 0.3 m. The 0.3 m box's metacentric height
#   GM = B^2 / (12 d) - (D - d) / 2 = 0.025 m is too small for SPH at dx = 0.02 (15
#   particles across) to hold it upright: on dynamic walls it rolled to 0.38 rad and
#   oscillated about a tilted equilibrium near 0.27 rad, where the real box has none,
#   and its draft then read +0.25 % (mDBC: +2.9 %, 0.48 rad);
#   upright at dx 0.0133 it read +2.5 % (mDBC +2.4 %; scatter 2.3-2.6 mm), at 0.01
#   -0.08 %. At 0.4 m (GM = 0.083 m) the box stays upright at 0.02 on both wall kinds
#   (5e-5 and 2.3e-4 rad) and its draft reads -0.10 % (dynamic walls, scatter 0.19 mm)
#   and -0.18 % (mDBC, 0.7 mm) (session 15; tests/validation/floating_bench.run_draft).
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
    shape: {type: box, min: [0.4, 0.4], max: [0.8, 0.6]}
    density: 500.0
time:
  end: 2.0
output:
  interval: 0.05
probes:
  - {name: box, type: body, body: box, interval: 0.005}
  - {name: level, type: gauge, position: [0.15], interval: 0.005}
