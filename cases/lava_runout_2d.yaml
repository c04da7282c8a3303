# yaml-language-server: $schema=../schemas/case.schema.json
#
# Lava run-out, variable against constant viscosity (2D): a pool of basaltic lava at
# 1400 K, 12 m long and 4-6 m deep, is released at the head of a 10 degree slope 60 m long
# and runs out onto a plain, cooling through the ground (held at 300 K). Its viscosity
# follows an Arrhenius law in T (3000 Pa s at 1400 K, x4 at 1300 K, capped at 3e4 Pa s,
# x10, below 1230 K): the cooled base stiffens and the flow stops shorter. The twin is
# the same run with a constant 3000 Pa s (a command-line override, below); the front
# (probes/front.csv, max) of the two against time is docs/gallery/lava_runout.png
# (scripts/plot_lava_runout.py). At t = 30 s the flow's bulk (its farthest particle with
# three neighbours within 0.5 m) stands at 80.1 m (Arrhenius) against 85.2 m (constant),
# both still creeping. The probe's max reads lone particles that run ahead of the flow
# from the foot of the slope (102.6 m and 92.0 m at 30 s).
# Reproduces: "Volcanic Lava Flows ... Effect of variable viscosity on run-out distance:
#   Comparison between run-out distances predicted for constant and variable viscosity
#   lava flows" in P. W. Cleary, "Large scale industrial and geophysical flow modelling"
#   (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt). Simplified: 2D, a straight
#   slope and plain instead of the seed's 1:100 scaled topography, a released pool
#   instead of the 2.6 m lava jet, no crust, no radiation from the surface.
# Cooling, exaggerated: the lava's conductivity is 4000 W/m/K (real basalt about 2),
#   standing for the crust's and the base's cooling of a flow over hours, compressed
#   into 30 s; at k = 400 only the row of particles on the ground cooled and the two
#   run-outs differed by 1.3 % (measured at h = 1.3 dx, not re-measured). The ground is
#   held at 300 K (Morris' extrapolation, physics/thermal.py), as this case was made
#   while the heat-transfer wall term had the wrong sign (docs/gallery/README.md,
#   problem 8). That term is fixed and validated since; lava_runout_3d cools through
#   `thermal: {heat_transfer_coefficient: ..., temperature: 300.0}` on its ground, the
#   natural choice for a new case.
# Scheme: the default (Wendland C2, h = 1.5 dx = 0.375 m, particle shifting on).
# Size: spacing 0.25 m; 956 lava particles, 4,099 ground wall particles.
# Expected runtime: about 2 minutes to t = 30 s (108 s measured, 57,816 steps: the
#   viscous limit of the capped 3e4 Pa s, 5.1e-4 s, sets the step; the constant-viscosity
#   twin 41 s, 20,489 steps; 1 numba thread on a 2-core machine shared with another job).
# Twin: `sphcli run cases/lava_runout_2d.yaml --set materials.lava.viscosity=3000.0
#   --set "output.fields=[velocity, temperature, material]" -o runs/lava_runout_2d_constant`
#   (the `viscosity` frame field exists only with a viscosity law: leaving it in the
#   fields of a Newtonian run stops the run at its first frame with a KeyError).
# Production resolution: `sphcli run cases/lava_runout_2d.yaml --set particles.spacing=0.1`
#   (6x the particles, 6x the steps from the viscous limit: over an hour).
# Look at: docs/gallery/lava_runout.png, probes/front.csv of both runs; the temperature
#   and viscosity fields (`sphcli postprocess render runs/lava_runout_2d --field
#   temperature`): the cooled, stiff base and front; probes/lava.csv (thermal_energy
#   falls by heat_into_walls, 11.4 GJ per metre of width by 30 s, 4.4 % of it).
name: lava_runout_2d
description: A lava flow down a 10 degree slope onto a plain, Arrhenius viscosity and cooling through the ground
dimensions: 2

domain:
  min: [-3.0, -3.0]
  max: [165.0, 20.0]

particles:
  spacing: 0.25
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  lava:                      # basaltic lava; viscosity x4 at 1300 K, x10 (the max) below 1230 K
    type: fluid
    density: 2600.0
    viscosity: {law: arrhenius, reference: 3000.0, reference_temperature: 1400.0,
                activation_temperature: 25000.0, max: 3.0e4}
    reference_velocity: 6.0    # c_s = 60 m/s
    thermal: {conductivity: 4000.0, specific_heat: 1200.0}   # k x2000: see the header

bodies:
  - name: lava               # a 12 m long, 4-6 m deep pool behind the head of the slope
    role: fluid
    material: lava
    shape: {type: polygon, points: [[0.0, 10.58], [12.0, 8.464], [12.0, 14.5], [0.0, 14.5]]}
    initial: {hydrostatic: true, temperature: 1400.0}
  - name: ground             # back wall, a 10 degree slope 60 m long, then a plain to 160 m
    role: wall
    shape: {type: polygon, points: [[-1.0, 16.0], [0.0, 16.0], [0.0, 10.58], [60.0, 0.0], [160.0, 0.0], [160.0, -2.0], [-1.0, -2.0]]}
    fluid_side: outside
    thermal: {temperature: 300.0}   # held; see the header for heat_transfer_coefficient

time:
  end: 30.0
  cfl: 0.25

output:
  directory: runs/lava_runout_2d
  interval: 0.5
  fields: [velocity, temperature, viscosity, material]

probes:
  - {name: front, type: extent, material: lava, axis: x, interval: 0.1}
  - {name: lava, type: totals, material: lava, interval: 0.1}

checkpoint:
  interval: 10.0
  keep: 2

numerics:
  artificial_viscosity: 0.05
