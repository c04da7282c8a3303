# yaml-language-server: $schema=../schemas/case.schema.json
#
# High pressure die casting of a coaster, isothermal (2D): the twin of
# cases/hpdc_coaster_thermal_2d.yaml without heat (no thermal, phase_change, die or inlet
# temperature keys; otherwise the same file). Liquid aluminium is shot at 4 m/s from a
# chamber through a 12 mm gate (5.3 m/s there) into a 90 mm disc cavity: the jet
# crosses the disc, splashes on its far wall, runs back round both sides and the disc
# fills from the rim inwards round two voids; inflow stops at t = 0.105 s, the run at
# 0.12 s. Compare the velocity frames with the thermal twin's.
# Reproduces: "Coaster as a test case" in P. W. Cleary, "Large scale industrial and
#   geophysical flow modelling" (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt):
#   "Coupled thermal and flow / Isothermal". Simplified: 2D plan view of the coaster (a
#   disc), no air, no vents or overflows.
# Walls: the inlet sits in a chamber wider than the gate, more than a kernel support from
#   every wall (see docs/gallery/README.md). Without heat the die has its 3 layers of wall
#   particles (844); the thermal twin's conducting die, 10 mm deep, has 2,034 (about 7
#   layers: its wall band spans the die's depth).
# Size: spacing 1.5 mm; 844 wall particles; 2,810 metal particles injected (none lost).
# Expected runtime: about 30 s (26 s measured, 17,065 steps, 1 numba thread on a busy
#   2-core machine; numba compile excluded).
# Production resolution: `sphcli run cases/hpdc_coaster_isothermal_2d.yaml --set
#   particles.spacing=0.0005` (9x the particles, 3x the steps).
# Look at: the velocity field (`sphcli postprocess render runs/hpdc_coaster_isothermal_2d
#   --field velocity --times 0.03 --times 0.06 --times 0.1`); probes/front.csv (max: the
#   jet front's height), probes/top.csv (pressure and velocity at the top of the disc).
name: hpdc_coaster_isothermal_2d
description: Aluminium die cast into a disc-shaped coaster cavity, isothermal (the twin of hpdc_coaster_thermal_2d)
dimensions: 2

domain:
  min: [-0.06, -0.095]
  max: [0.06, 0.06]

particles:
  spacing: 0.0015
  smoothing_ratio: 1.3
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  aluminium:
    type: fluid
    density: 2385.0
    viscosity: 1.3e-3
    reference_velocity: 6.0    # c_s = 60 m/s: 5.3 m/s in the gate

bodies:
  - name: die
    role: wall
    shape:
      type: union
      shapes:
        - {type: sphere, center: [0.0, 0.0], radius: 0.045}           # the coaster: a 90 mm disc
        - {type: box, min: [-0.006, -0.065], max: [0.006, -0.04]}     # gate, 12 mm wide
        - {type: box, min: [-0.015, -0.085], max: [0.015, -0.065]}    # chamber round the inlet
    fluid_side: inside

inlets:
  - name: shot               # in the chamber, 6 mm above its floor
    material: aluminium
    shape: {type: box, min: [-0.008, -0.079], max: [0.008, -0.079]}
    velocity: [0.0, 4.0]
    start: 0.0
    stop: 0.105

time:
  end: 0.12
  cfl: 0.25

output:
  directory: runs/hpdc_coaster_isothermal_2d
  interval: 0.005
  fields: [velocity, pressure, material]

probes:
  - {name: melt, type: totals, material: aluminium, interval: 0.001}
  - {name: front, type: extent, material: aluminium, axis: y, interval: 0.001}
  - {name: top, type: point, position: [0.0, 0.04], fields: [pressure, velocity], interval: 0.001}

checkpoint:
  interval: 0.05
  keep: 2

numerics:
  artificial_viscosity: 0.05
