# yaml-language-server: $schema=../schemas/case.schema.json
#
# 2D bubble column (issue 16): a sparger 1 cm above the floor of a 0.2 m wide tank of
# water, 0.4 m deep, releases 200 air bubbles of 2 mm per second for the whole run.
# The bubbles (discrete, physics/bubbles.py; not SPH particles) rise under buoyancy
# against Tomiyama's drag for clean water (a lone 2 mm bubble rises at 0.29 m/s, a
# 4 mm one at 0.24 m/s), collide, coalesce when they touch and approach, split above a
# Weber number of 3.5 (at their rise velocity: above 4.8 mm), and leave at the free
# surface, where they are counted.
# Shows: the sparger's plume; small bubbles catching up with the slower large ones and
#   merging, the merged ones splitting again, a size distribution of 2 to about 5 mm;
#   the first bubbles reach the surface at 1.3 s, then the count in the column levels
#   off at 100-140 (probes/totals.csv: bubbles, gas_volume, escaped_bubbles).
# Measured to t = 3 s: 599 bubbles emitted, 2,179 merges, 1,784 splits, 96 escaped,
#   108 in the column (a quarter above 3 mm, the largest 4.9 mm), rising at 0.22-0.30
#   m/s; the gas in the column levels off at 2.5-2.6e-4 m^3 per metre of depth.
# 2D: the bubbles are spheres whose centres move in the plane; each stands for a row of
#   bubbles 5 mm apart along z (bubbles.row_spacing, default the particle spacing), 200
#   per metre of depth. That is still only about 1 % gas in the plume: its pull on the
#   water (1.0 N per metre of depth at 0.6 s) drives the water in the plume up at
#   0.7 mm/s on average over 2-3 s, below the water's own settling noise (at most 3 cm/s
#   by 3 s), and the plume stays 2.2 cm wide. `--set bubbles.row_spacing=0.0005` (ten
#   times the gas per metre) drives the plume's water at 7 cm/s by 0.6 s.
# Size: 3,200 fluid and 714 wall particles at spacing 0.005 m; the bubbles (2-5 mm)
#   are below a spacing (the point-bubble model samples the water around each).
# Expected runtime: about 3-4 minutes to t = 3 s, 37,000 steps (218 s of stepping,
#   223 s in all, measured with 1 numba thread on a busy 2-core machine).
# Production resolution: `--set particles.spacing=0.0025` (4x the particles, 2x the
#   steps; the rows then default 2.5 mm apart, twice the gas per metre of depth: add
#   `--set bubbles.row_spacing=0.005` to keep it); `--end 10` for a steady plume.
# Look at: the frames in ParaView (runs/bubble_column_2d/bubble_column_2d.pvd: the
#   water, part 0, and the bubbles, part 2, frames/bubble_column_2d_bubbles_*.vtu, as
#   Point Gaussian scaled by `diameter`), or `sphcli postprocess render
#   runs/bubble_column_2d --field velocity` (the bubbles as white circles of their
#   size); probes/totals.csv.
name: bubble_column_2d
description: Air bubbles from a sparger rising, coalescing and splitting in a 2D water column
dimensions: 2

domain:
  min: [-0.03, -0.03]
  max: [0.23, 0.5]

particles:
  spacing: 0.005
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, -9.81]

materials:
  water:
    type: fluid
    density: 998.2
    viscosity: 1.002e-3
    sound_speed: 20.0        # 10 sqrt(g H) for H = 0.4 m

bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.2, 0.4]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.2, 0.48]}
    open_faces: ["+y"]

bubbles:
  gas: {density: 1.2, surface_tension: 0.0728}      # air in water at 20 C
  drag: tomiyama_pure
  emitters:
    - {name: sparger, region: {type: box, min: [0.09, 0.01], max: [0.11, 0.02]},
       rate: 200.0, diameter: 2.0e-3}
  coalescence: true
  breakup_weber: 3.5       # We = rho_l |v - u|^2 d / sigma: at their rise velocity, above 4.8 mm
  seed: 1

time:
  end: 3.0

output:
  directory: runs/bubble_column_2d
  interval: 0.05
  fields: [velocity, pressure]

probes:
  - {name: totals, type: totals, interval: 0.01}

checkpoint:
  interval: 1.0
  keep: 2
