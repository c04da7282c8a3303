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
#   merging, the merged ones splitting again, a size distribution of 1 to about 5 mm;
#   the first bubbles reach the surface at 1.3 s, then the count in the column stays
#   at 78-122 over 2-3 s (probes/totals.csv: bubbles, gas_volume, escaped_bubbles).
# Measured to t = 3 s: 599 bubbles emitted, 6,401 merges, 6,018 splits, 98 escaped,
#   118 in the column (a quarter above 3 mm, the largest 4.5 mm), rising at 0.13-0.36
#   m/s (5-95 % over 2-3 s); the gas in the column stays at 2.4-2.8e-4 m^3 per metre of
#   depth over 2-3 s.
# 2D: the bubbles are spheres whose centres move in the plane; each stands for a row of
#   bubbles 5 mm apart along z (bubbles.row_spacing, default the particle spacing), 200
#   per metre of depth. That is still only about 1 % gas in the plume, but its pull on
#   the water (1.0 N per metre of depth at 0.6 s) drives the water in the middle of the
#   column (|x - 0.1 m| < 11 mm) up at 24 mm/s on average over 2-3 s, in streaks of up
#   to 7 cm/s by 3 s, and the plume wanders and spreads to 6.6 cm (5-95 % of the
#   bubbles' x over 2-3 s). `--set bubbles.row_spacing=0.0005` (ten times the gas per
#   metre) drove the plume's water at 7 cm/s by 0.6 s (measured at h = 1.3 dx without
#   shifting, not re-measured).
# Scheme: the default (Wendland C2, h = 1.5 dx = 7.5 mm, particle shifting on).
# Size: 3,200 fluid and 714 wall particles at spacing 0.005 m; the bubbles (1-5 mm)
#   are below a spacing (the point-bubble model samples the water around each).
# Expected runtime: about 3-4 minutes to t = 3 s, 32,000 steps (209 s of stepping,
#   213 s in all, measured with 1 numba thread on a 2-core machine shared with another
#   job).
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
