# yaml-language-server: $schema=../schemas/case.schema.json
#
# 2D dam break: a water column 0.114 m wide and 0.228 m high (aspect n^2 = 2) collapses
# into a 0.60 m x 0.35 m tank open at the top.
# Reproduces: J. C. Martin & W. J. Moyce, Phil. Trans. R. Soc. Lond. A 244 (1952) 312,
#   "An experimental study of the collapse of liquid columns on a rigid horizontal
#   plane", the n^2 = 2 column: surge-front position x/a against t sqrt(2 g / a),
#   with a = 0.114 m.
# Size: about 1600 fluid particles and 1000 wall particles (3 layers) at spacing 0.004 m.
# Expected runtime: about a minute on a laptop core (numba compile excluded).
# Look at: probes/front.csv (max column: the surge front, compare with Martin & Moyce),
#   probes/p_wall.csv (impact pressure on the right wall near t = 0.35 s),
#   probes/h_mid.csv (water height at mid-tank), and the pressure field in ParaView
#   (runs/dam_break_2d/dam_break_2d.pvd).
name: dam_break_2d
description: Collapse of a water column in a tank (Martin & Moyce 1952, n^2 = 2)
dimensions: 2

domain:                     # particles leaving it are removed, counted and reported
  min: [-0.05, -0.05]
  max: [0.70, 0.40]
  periodic: [false, false]  # per axis; a periodic axis has no walls

particles:
  spacing: 0.004            # initial spacing dx; h = smoothing_ratio * spacing, and
                            # smoothing_ratio (default 1.5) is best left alone
  kernel: wendland_c2       # wendland_c2 | cubic_spline | quintic_spline (at least)

gravity: [0.0, -9.81]

materials:
  water:
    type: fluid
    density: 1000.0         # rest density rho0
    viscosity: 1.0e-3       # dynamic viscosity mu
    sound_speed: 25.0       # c_s; or give reference_velocity V and get c_s = 10 V
    eos: {gamma: 7.0}       # P = rho0 c_s^2 / gamma ((rho/rho0)^gamma - 1)

bodies:
  - name: column
    role: fluid             # fluid | solid | wall | rigid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.114, 0.228]}
    initial: {hydrostatic: true}          # density/pressure set from gravity
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.60, 0.35]}
    open_faces: ["+y"]                    # a box wall is its faces; these are left open
    boundary: {method: dynamic_particles} # dynamic_particles (default) | wall_force

time:
  end: 0.6
  cfl: 0.25                 # dt from the CFL, viscous and force limits, times cfl
  dt_max: 1.0e-3

output:
  directory: runs/dam_break_2d   # relative to the working directory; `-o` overrides
  interval: 0.02                 # simulated seconds between frames
  fields: [velocity, pressure, density, material]

probes:
  - {name: front, type: extent, material: water, axis: x, interval: 0.002}
  - {name: p_wall, type: point, position: [0.60, 0.01], fields: [pressure], interval: 0.001}
  - {name: h_mid, type: gauge, position: [0.30], interval: 0.002}

checkpoint:
  interval: 0.1             # simulated seconds
  keep: 2                   # newest N kept

numerics:
  artificial_viscosity: 0.05  # Monaghan alpha; 0.01 (default) lets the impact ring
