# 2D dam break: a water column a wide and 2a high (n^2 = 2) collapses along a dry floor.
# Reproduces: Martin & Moyce, Phil. Trans. R. Soc. A 244 (1952) 312, fig. 3, n^2 = 2:
#   surge front Z = z / a against T = t sqrt(2 g / a) (digitised data in
#   tests/validation/analytic.py, VALIDATION.md section 1a).
# a = 0.1 m (25 particles at spacing 0.004: the default suite; 50 at 0.002: validate.py).
#   Tank 0.6 m long (Z = 6), so the front runs free until T > 3.
# Scheme: the defaults (particle shifting on): 4.0 % (a/dx = 25, best time shift 0.22)
#   and 4.6 % (50, shift 0.25, the check's bound; worst at T = 1.21, the front ahead).
#   Artificial viscosity 0.05, which this case set before shifting was on by default:
#   4.0 % (0.21) and 3.5 % (0.25, the bound). Without shifting, at 0.05: 4.1 % (0.19)
#   and 3.6 % (0.24); at 0.01 3.9 % and 4.1 %, the shift at the bound at a/dx = 50.
#   (At h = 1.3 dx, the default before session 11: 4.2 % and 3.6 %, shifts 0.21 and
#   0.245.)
# Expected runtime: about 20 s at a/dx = 25, a few minutes at a/dx = 50 (to T = 3.2).
# Look at: probes/front.csv, column max (the front is taken as max + dx/2, the edge of
#   the front particle's volume).
name: dam_break_mm
description: Collapse of a water column (Martin & Moyce 1952, n^2 = 2)
dimensions: 2
domain:
  min: [-0.05, -0.05]
  max: [0.65, 0.40]
particles:
  spacing: 0.004
gravity: [0.0, -9.81]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 20.0       # 10 x sqrt(2 g 2a), the largest speed of the collapse
bodies:
  - name: column
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.2]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.35]}
    open_faces: ["+y"]
time:
  end: 0.23                 # T = 3.25
  cfl: 0.25
output:
  interval: 0.02
probes:
  - {name: front, type: extent, material: water, axis: x, interval: 0.002}
