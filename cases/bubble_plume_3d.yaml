# yaml-language-server: $schema=../schemas/case.schema.json
#
# 3D bubble plume (issue 16: "a sparger under water, with coalescence"): a square tank
# 0.3 x 0.3 m of water 0.4 m deep; a sparger 4-5 cm above the middle of the floor (a
# 4 x 4 x 1 cm box) releases 600 air bubbles of 2 mm and 300 of 3 mm per second
# (6.8e-6 m^3/s, 0.4 L/min) for the whole run. The bubbles (discrete, physics/bubbles.py;
# not SPH particles) rise under buoyancy against Tomiyama's drag for clean water (the
# closure of cases/bubble_column_2d.yaml, so the two compare; in still water a lone 2 mm
# bubble rises at 0.29 m/s, a 3 mm one at 0.25, so the small ones catch up with the large
# ones; the contaminated closure would slow the 2 mm ones to 0.21 m/s, below the 3 mm
# ones, and contamination mostly suppresses coalescence, which the model keeps on),
# merge when they touch and approach, split above a Weber number of 3.5 (at their rise
# velocity: above 4.8 mm) and leave at the free surface, where they are counted. In 3D
# each bubble is one bubble, and the water takes its drag and added mass (about its
# buoyancy, 4e-5 N for a 2 mm bubble).
# Shows: a plume of bubbles 5 cm wide over the sparger; 2 mm bubbles catching up with
#   3 mm ones and merging all the way up into 2.5-4.3 mm ones (the merged share of the
#   bubbles grows from 4 % over the sparger to 37 % under the surface), a few splitting
#   again; the first reach the surface at 1.14 s, then the count in the tank levels
#   off at 860-925 (probes/totals.csv: bubbles, gas_volume, escaped_bubbles).
# Measured to t = 3 s (checkpoint counters): 2,699 bubbles emitted, 931 merges, 72
#   splits, 0 bounces, 927 escaped, 913 in the tank at 3 s (54 % of 2.0 mm, 26 % of
#   3.0 mm, the rest merged ones of 2.5-4.3 mm; 4.95 mm the largest in any frame); the
#   gas volume in the tank 9.2e-6 m^3 (t = 1.5-3 s), so the bubbles pull the water up
#   with 0.09 N. Rise speeds (frames at 2 and 3 s): 2 mm 0.29 m/s, 3 mm 0.25 m/s, 3.5-4.3
#   mm 0.24 m/s: their still-water terminal speeds.
# Water upwelling: hardly any. Mean vertical velocity of the water in a column of
#   radius 4 cm over the sparger, z = 0.1-0.3 m, over the 31 frames of t = 1.5-3 s:
#   +2.3 mm/s (frame to frame std 2.8 mm/s; radius 2.5 cm: +3.5 mm/s); away from it
#   (radius > 9 cm): -0.6 mm/s. The same case without bubbles (emitters started after
#   the end) gives +0.4 mm/s (std 5.7 mm/s) in the column. Point probes, t = 1.5-3 s
#   (with bubbles / without): plume_axis (0.15, 0.15, 0.2) +2.9 / -0.5 mm/s, plume_top
#   (0.15, 0.15, 0.3) +5.0 / -2.9 mm/s, side (0.05, 0.15, 0.2) +1.8 / -3.0 mm/s, each
#   with 4-11 mm/s rms. So the bubbles drive a few mm/s of upwelling, no more than the
#   water's own noise; a start-up pulse of +39 mm/s in the column at 0.5 s (+10 mm/s
#   without bubbles) dies out by 1 s. The water's speeds in the pictures (up to 0.18
#   m/s at 0.5 s, 0.07 m/s at 3 s) are mostly the tank's settling: without bubbles its
#   kinetic energy rises from 1e-4 J at 0.2 s to 0.039 J at 0.5 s (water in the
#   corners at 0.13 m/s) and decays to 0.005 J by 3 s. Five times the gas (4,500
#   bubbles/s, to 1.1 s) gave +50-63 mm/s in the column at 0.4-0.7 s, falling to +20-23
#   mm/s at 0.9-1.1 s (without bubbles -4 to +25 and +10-15 mm/s then);
#   numerics.artificial_viscosity 0 or numerics.shifting 2 (to 2 s) changed nothing
#   (column +4-5 mm/s at t = 1.5-2 s). Not understood yet: the water does take the pull
#   (at 0.4 s its share summed to 0.0270 N against the bubbles' buoyancy of 0.0264 N),
#   and 0.09 N on the 6 kg of water within a kernel's reach of the plume (radius 7.5
#   cm) is 0.015 m/s^2: 4.5 cm/s in 3 s if nothing held it back. A stronger pull does
#   move it, far more than in proportion: 300 bubbles/s of 8 mm and no breakup (`--set
#   'bubbles.emitters[0].diameter=8.0e-3' --set 'bubbles.emitters[0].rate=300.0' --set
#   'bubbles.emitters[1].start=50.0' --set 'bubbles.emitters[1].stop=60.0' --set
#   bubbles.breakup_weber=100.0 --end 1.5`; 12x the gas, merging up to 29 mm: not this
#   case's physics) pull with 0.75 N at 1.5 s, and the column rises at +70-93 mm/s from
#   0.4 s to 1.5 s, steadily (away: -5 to -10 mm/s; plume_axis +126 mm/s, plume_top +147
#   mm/s over t = 0.8-1.5 s, against +14 and +39 mm/s without bubbles); 108 s wall.
# Size: 4,500 water and 6,507 wall particles at spacing 0.02 m, up to about 900 bubbles;
#   the bubbles (2-4 mm) are far below a spacing (the point-bubble model samples the
#   water around each, over the kernel's 5 cm).
# Expected runtime: about 4-5 minutes to t = 3 s, 9,276 steps (255 s and 267 s
#   measured with 1 numba thread on a busy 2-core machine, load 5-6).
# Production resolution: `--set particles.spacing=0.01` (8x the particles, 2x the
#   steps); `--end 10` for a steady plume.
# Look at: runs/bubble_plume_3d/bubble_plume_3d.pvd in ParaView, the water (part 0) and
#   the bubbles (part 2, frames/bubble_plume_3d_bubbles_*.vtu, as Point Gaussian scaled
#   by `diameter`); or `sphcli postprocess render runs/bubble_plume_3d --field velocity
#   --window 0.06 0.24 0.0 0.42` (a side view of the middle of the tank, the bubbles as
#   white circles of their size); probes/totals.csv and the three velocity probes.
name: bubble_plume_3d
description: Air bubbles from a sparger rising, coalescing and splitting in a 3D water tank
dimensions: 3

domain:
  min: [-0.05, -0.05, -0.05]
  max: [0.35, 0.35, 0.55]

particles:
  spacing: 0.02
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0, -9.81]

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
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.4]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.48]}
    open_faces: ["+z"]

bubbles:
  gas: {density: 1.2, surface_tension: 0.0728}      # air in water at 20 C
  drag: tomiyama_pure
  emitters:
    # one sparger, two sizes: 2 and 3 mm bubbles born in the same box, 4-5 cm up
    - {name: sparger_2mm, region: {type: box, min: [0.13, 0.13, 0.04], max: [0.17, 0.17, 0.05]},
       rate: 600.0, diameter: 2.0e-3}
    - {name: sparger_3mm, region: {type: box, min: [0.13, 0.13, 0.04], max: [0.17, 0.17, 0.05]},
       rate: 300.0, diameter: 3.0e-3}
  coalescence: true
  breakup_weber: 3.5       # We = rho_l |v - u|^2 d / sigma: at their rise velocity, above 4.8 mm
  seed: 1

time:
  end: 3.0

output:
  directory: runs/bubble_plume_3d
  interval: 0.05
  fields: [velocity, pressure]

probes:
  - {name: totals, type: totals, interval: 0.01}
  # the water's velocity on the plume's axis and 10 cm from a wall, away from it
  - {name: plume_axis, type: point, position: [0.15, 0.15, 0.2], fields: [velocity], interval: 0.01}
  - {name: plume_top, type: point, position: [0.15, 0.15, 0.3], fields: [velocity], interval: 0.01}
  - {name: side, type: point, position: [0.05, 0.15, 0.2], fields: [velocity], interval: 0.01}

checkpoint:
  interval: 1.0
  keep: 2
