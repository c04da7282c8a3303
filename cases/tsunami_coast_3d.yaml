# yaml-language-server: $schema=../schemas/case.schema.json
#
# A tsunami onto a coast with a building (3D; issue 15, the seed's 40 m tsunami): a
# solitary wave from a piston paddle (Goring's method) runs over a flat sea bed, shoals
# up a 1:5 slope with a bay in it, floods the land and strikes a building.
# Scale: the seed's wave at 1:200 (Froude): 40 m onto a coast in 100 m of water becomes
#   H = 0.2 m in h = 0.5 m (H / h = 0.4, below the 0.78 at which a solitary wave
#   breaks); times scale by sqrt(200) = 14.1, forces per length by 200^2.
# Wave: Goring (1978): eta = H sech^2(k (x - c t)), k = sqrt(3 H / (4 h^3)) = 1.55 1/m,
#   c = sqrt(g (h + H)) = 2.62 m/s; the paddle's stroke sqrt(16 H h / 3) = 0.730 m.
# Coast: geometry/tsunami_coast.csv (scripts/make_case_geometry.py): sea bed at
#   z = 0.2 m, rising at 1:5 from x = 3 m through the still-water level (0.7 m) at
#   x = 5.5 m onto land; a bay 0.1 m deep across y = 0.25 ... 0.75 m. The building: a
#   0.2 m x 0.2 m block on the land at x = 5.8 m, in front of the bay. The domain is
#   periodic in y (1 m: a row of bays and buildings), so the basin needs no side walls.
# Size: 17,416 fluid and 11,408 wall particles at spacing 0.05 m (10 in the depth;
#   coarse: a production run would take 0.025 m and 8 times as many).
# Expected runtime: about 8 minutes on one core to t = 5 s (9,559 steps).
# Measured: the crest 0.19-0.205 m above the still water at the four gauges, at the
#   building at t = 3.5 s, the flood at the end wall at 4.0 s, the largest force on the
#   building 191 N along x (docs/gallery).
# Scheme: the defaults, the material's sound speed 30 m/s (11 sqrt(g (h + H))).
# Look at: probes/g_*.csv (the wave shoaling: its height rises toward the shore),
#   probes/runup.csv (max: the flood's reach along x), probes/building.csv (the
#   water's force on the building); the frames for the flood round the building.
name: tsunami_coast_3d
description: A solitary wave (1:200 tsunami) onto a coast with a bay and a building
dimensions: 3

domain:                                 # periodic across the coast: a row of bays 1 m apart
  min: [-0.5, 0.0, -0.1]
  max: [6.7, 1.0, 1.4]
  periodic: [false, true, false]

particles:
  spacing: 0.05
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0, -9.81]

materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 30.0

bodies:
  - name: sea
    role: fluid
    material: water
    shape:                              # the water above the coast, up to z = 0.7 m
      type: difference
      shapes:
        - {type: box, min: [0.0, 0.0, 0.2], max: [6.4, 1.0, 0.7]}
        - {type: heightmap, file: geometry/tsunami_coast.csv, origin: [-0.4, 0.0, 0.0], cell: 0.05}
    initial: {hydrostatic: true}
  - name: coast
    role: wall
    shape: {type: heightmap, file: geometry/tsunami_coast.csv, origin: [-0.4, 0.0, 0.0], cell: 0.05}
    fluid_side: outside                 # the water is above it
  - name: end
    role: wall
    shape: {type: box, min: [6.4, 0.0, 0.6], max: [6.6, 1.0, 1.2]}
    fluid_side: outside                 # the end of the land
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.3, 0.0, 0.2], max: [0.0, 1.0, 1.1]}
    fluid_side: outside
    motion: {type: wave_paddle, kind: solitary, height: 0.2, depth: 0.5, direction: [1.0, 0.0, 0.0]}
  - name: building
    role: wall
    shape: {type: box, min: [5.8, 0.4, 0.6], max: [6.0, 0.6, 1.0]}
    fluid_side: outside

time:
  end: 5.0

output:
  directory: runs/tsunami_coast_3d
  interval: 0.1
  fields: [velocity, pressure, material]

probes:
  - {name: g_offshore, type: gauge, position: [1.5, 0.5], interval: 0.01}
  - {name: g_toe, type: gauge, position: [3.0, 0.5], interval: 0.01}
  - {name: g_slope, type: gauge, position: [4.5, 0.5], interval: 0.01}
  - {name: g_shore, type: gauge, position: [5.3, 0.5], interval: 0.01}
  - {name: runup, type: extent, material: water, axis: x, interval: 0.01}
  - {name: building, type: body, body: building, interval: 0.01}

checkpoint:
  interval: 1.0
  keep: 2
