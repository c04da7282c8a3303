# yaml-language-server: $schema=../schemas/case.schema.json
#
# 2D gas-stirred ladle (issue 16, the seed's pyrometallurgy): argon injected through a
# porous plug in the middle of the floor of a 1 m wide ladle of liquid steel, 0.8 m
# deep, as 200 bubbles of 10 mm per second. The bubbles (discrete, physics/bubbles.py;
# not SPH particles) rise against Tomiyama's drag for a contaminated melt, bounce off
# each other (no coalescence: one bubble size, as ladle models often take it), and
# leave at the free surface (the ladle's "eye"); their drag drives the
# bath: a plume up the middle, outflow along the surface, return flow down both walls
# and inflow along the floor, two counter-rotating loops.
# 2D: each bubble stands for a row of bubbles 2 cm apart along z (bubbles.row_spacing,
#   default the particle spacing), 50 per metre of depth: 5.2e-3 m^3 of (hot) argon
#   per second per metre of ladle depth.
# Measured (mean over t = 6-10 s, from the frames): the plume's metal rises at
#   0.25 m/s (|x - 0.5| < 0.1 m, 0.2 < y < 0.6 m; 0.46 m/s at the plume probe,
#   (0.5, 0.5)), spreads outward under the surface at 0.11 m/s (0.6 < y < 0.75 m),
#   comes down the walls at 0.054 m/s (x < 0.15 or x > 0.85 m; the wall probes at
#   (0.1, 0.4) and (0.9, 0.4): 0.074 and 0.093 m/s) and back along the floor at
#   0.041 m/s (y < 0.15 m); the mean speed of the bath is 0.11 m/s, steady from about
#   3 s (kinetic energy 76-100 J per metre of depth). The first bubbles reach the
#   surface at 2.0 s; then 267-302 are in the bath, 7.0-7.9e-3 m^3 of gas per metre of
#   depth, rising at 0.32-0.78 m/s (5-95 %) in a plume 10 cm wide; by 10 s 1,999 have
#   been emitted and 1,714 have left. The plume is dense in the plane (its bubbles
#   cover about 30 % of it): 3.6 million bounces in 10 s.
# Size: 2,000 fluid and 498 wall particles at spacing 0.02 m (the bubbles are half a
#   spacing); c_s = 28 m/s, 43,947 steps to t = 10 s.
# Expected runtime: about 2-3 minutes to t = 10 s (117 s of stepping, 119 s in all,
#   measured with 1 numba thread on a busy 2-core machine).
# Production resolution: `--set particles.spacing=0.01` (4x the particles, 2x the
#   steps; add `--set bubbles.row_spacing=0.02` to keep the gas per metre of depth),
#   `--end 30` for the long-time circulation; `--set bubbles.coalescence=true --set
#   bubbles.breakup_weber=8` lets the bubbles merge and split (they then churn: at the
#   coarse default 96,000 splits and 92,000 merges in 10 s at 100 bubbles/s).
# Look at: `sphcli postprocess render runs/gas_stirred_ladle_2d --field velocity`
#   (the bubbles as white circles of their size over the metal), the frames in
#   ParaView (runs/gas_stirred_ladle_2d/gas_stirred_ladle_2d.pvd: the metal, part 0,
#   as Glyphs of `velocity` to see the loops; the bubbles, part 2), probes/plume.csv,
#   wall_left.csv and wall_right.csv (the plume and the return flow) and totals.csv
#   (bubbles, gas_volume, escaped_bubbles).
name: gas_stirred_ladle_2d
description: Argon bubbles from a bottom plug stirring a 2D ladle of liquid steel
dimensions: 2

domain:
  min: [-0.1, -0.1]
  max: [1.1, 1.3]

particles:
  spacing: 0.02
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, -9.81]

materials:
  steel:
    type: fluid
    density: 7000.0          # liquid steel at 1600 C [kg/m^3]
    viscosity: 6.0e-3        # [Pa s]
    sound_speed: 28.0        # 10 sqrt(g H) for H = 0.8 m

bodies:
  - name: steel
    role: fluid
    material: steel
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 0.8]}
    initial: {hydrostatic: true}
  - name: ladle
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.1]}
    open_faces: ["+y"]

bubbles:
  gas: {density: 0.3, surface_tension: 1.5}    # argon at 1600 C; steel-argon
  drag: tomiyama_contaminated
  emitters:
    - {name: plug, region: {type: box, min: [0.47, 0.01], max: [0.53, 0.03]},
       rate: 200.0, diameter: 0.01}
  coalescence: false       # they bounce off each other (restitution 0.5) at 10 mm
  seed: 1

time:
  end: 10.0

output:
  directory: runs/gas_stirred_ladle_2d
  interval: 0.1
  fields: [velocity, pressure]

probes:
  - {name: totals, type: totals, interval: 0.05}
  - {name: plume, type: point, position: [0.5, 0.5], fields: [velocity], interval: 0.05}
  - {name: wall_left, type: point, position: [0.1, 0.4], fields: [velocity], interval: 0.05}
  - {name: wall_right, type: point, position: [0.9, 0.4], fields: [velocity], interval: 0.05}

checkpoint:
  interval: 2.0
  keep: 2
