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
#   merging, the merged ones splitting again, a size distribution of 2 to about 4 mm;
#   the first bubbles reach the surface at 1.25 s, then the count in the column levels
#   off at 120-150 (probes/totals.csv: bubbles, gas_volume, escaped_bubbles).
# Measured to t = 3 s: 600 bubbles emitted, 3,157 merges, 2,781 splits, 98 escaped,
#   126 in the column (a quarter above 3 mm, the largest 4.2 mm), rising at 0.23-0.30
#   m/s; the gas volume in the column levels off at 1.2-1.3e-6 m^3 (per metre of depth).
# 2D: the bubbles are spheres whose centres move in the plane; each stands for a row of
#   bubbles 1 m apart along z, so their drag on the water (per metre of depth) is small:
#   the water stays nearly at rest and the plume stays 2.5 cm wide.
# Size: 3,200 fluid and 714 wall particles at spacing 0.005 m; the bubbles (2-4 mm)
#   are below a spacing (the point-bubble model samples the water around each).
# Expected runtime: about 3-4 minutes to t = 3 s, 37,000 steps (183 s and 219 s
#   measured with 1 numba thread on a busy 2-core machine, compile included).
# Production resolution: `--set particles.spacing=0.0025` (4x the particles, 2x the
#   steps); `--end 10` for a steady plume.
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
