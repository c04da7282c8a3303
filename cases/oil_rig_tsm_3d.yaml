# yaml-language-server: $schema=../schemas/case.schema.json
#
# A moored platform in waves, taut-spread (TSM) mooring (issue 15; the seed's offshore
# study): a 32,000 t platform in 500 m of water on four cables at 45 degrees, driven by
# 11 m waves from a force attractor in a periodic domain, the waves damped past it.
# Compare with cases/oil_rig_tlp_3d.yaml (the same platform on vertical tendons):
#   scripts/compare_moorings.py plots the surge, heave, pitch and tension of both.
# Platform: a hull 40 m x 40 m x 30 m (a block standing for the seed's columns and
#   pontoons), mass 3.2e7 kg, its bottom at z = -24 m: it displaces 38,400 m^3, a
#   buoyancy of 3.861e8 N against its weight of 3.139e8 N; the tendons hold the
#   difference, 1.8e7 N each. Its inertia is that of the block (given mass).
# Cables: the tendons' steel (E = 2.0e11 Pa, d = 0.8 m, EA = 1.005e11 N, 300 kg/m) from
#   the same corners at 45 degrees in the x-z plane, outward, to anchors on the seabed at
#   z = -500 m, 476 m out (673.17 m apart); each holds a quarter of the excess buoyancy
#   vertically, so its tension is 1.8e7 N / cos 45 = 2.55e7 N and its unstretched
#   length 672.995 m (EA dL / L); the horizontal pulls of the fore and aft pairs cancel
#   at rest and resist surge in the waves.
# Water: the SPH water is 120 m deep (x 450 m, y 60 m, both periodic: a row of
#   platforms 60 m apart): the waves are in deep water (T = 12 s, L = 225 m, kh = 3.4),
#   so their motion has died out to e^(-kh) = 3.5 % at the SPH floor; the cables below
#   it hang in still water (the mooring lines need no particles: MoorDyn carries their
#   water).
# Waves: a forcing zone over 0 <= x <= 112.5 m (half a wavelength) makes H = 11 m,
#   T = 12 s, ramped in over 12 s; a damping zone over 320 <= x <= 450 m takes them out
#   before they re-enter the forcing zone.
# Size: 25,600 fluid and 4,704 wall particles at spacing 5 m (about 5 in the draft).
# Expected runtime: about 14 minutes on one core to t = 40 s (6,974 steps).
# Measured (t > 20 s, after the ramp): surge within 0.3 m, heave +-0.23 m, pitch
#   -1.8 ... +5.4 degrees, fairlead tension 1-80 MN (a cable near slack in the troughs);
#   the TLP case surges to 7.8 m but hardly pitches (docs/gallery). Wall time 817 s on
#   one core.
# Scheme: the defaults; the material's sound speed 300 m/s (8 sqrt(g h) of the SPH
#   depth, 280 m/s); the numbers are those of a coarse model, for the TLP/TSM comparison.
# Look at: probes/platform.csv (position_x: surge, position_z: heave, pitch),
#   probes/cable_*.csv (fairlead and anchor tension).
name: oil_rig_tsm_3d
description: A 32,000 t platform on four cables at 45 degrees in 11 m waves (issue 15)
dimensions: 3

domain:
  min: [0.0, -30.0, -140.0]
  max: [450.0, 30.0, 40.0]
  periodic: [true, true, false]

particles:
  spacing: 5.0
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0, -9.81]

materials:
  seawater:
    type: fluid
    density: 1025.0
    viscosity: 1.0e-3
    sound_speed: 280.0

bodies:
  - name: sea
    role: fluid
    material: seawater
    shape: {type: box, min: [0.0, -30.0, -120.0], max: [450.0, 30.0, 0.0]}
    initial: {hydrostatic: true}
  - name: floor
    role: wall
    shape: {type: box, min: [0.0, -30.0, -140.0], max: [450.0, 30.0, -120.0]}
    fluid_side: outside
  - name: platform
    role: rigid
    shape: {type: box, min: [205.0, -20.0, -24.0], max: [245.0, 20.0, 6.0]}
    mass: 3.2e7                       # [kg]; centre and inertia from the block

wave_zones:
  - name: attractor
    type: forcing
    region: {type: box, min: [0.0, -30.0, -130.0], max: [112.5, 30.0, 40.0]}
    height: 11.0
    period: 12.0
    depth: 120.0
    ramp: 12.0
    direction: [1.0, 0.0, 0.0]

damping_zones:
  - name: beach
    region: {type: box, min: [320.0, -30.0, -130.0], max: [450.0, 30.0, 40.0]}
    direction: [1.0, 0.0, 0.0]

moorings:
  - {name: cable_1, body: platform, fairlead: [207.5, -17.5, -24.0], anchor: [-268.5, -17.5, -500.0], length: 672.995, seabed: -500.0, youngs_modulus: 2.0e11, diameter: 0.8, mass_per_length: 300.0, segments: 20}
  - {name: cable_2, body: platform, fairlead: [242.5, -17.5, -24.0], anchor: [718.5, -17.5, -500.0], length: 672.995, seabed: -500.0, youngs_modulus: 2.0e11, diameter: 0.8, mass_per_length: 300.0, segments: 20}
  - {name: cable_3, body: platform, fairlead: [207.5, 17.5, -24.0], anchor: [-268.5, 17.5, -500.0], length: 672.995, seabed: -500.0, youngs_modulus: 2.0e11, diameter: 0.8, mass_per_length: 300.0, segments: 20}
  - {name: cable_4, body: platform, fairlead: [242.5, 17.5, -24.0], anchor: [718.5, 17.5, -500.0], length: 672.995, seabed: -500.0, youngs_modulus: 2.0e11, diameter: 0.8, mass_per_length: 300.0, segments: 20}

time:
  end: 40.0

output:
  directory: runs/oil_rig_tsm_3d
  interval: 1.0
  fields: [velocity, pressure, material]

probes:
  - {name: platform, type: body, body: platform, interval: 0.1}
  - {name: cable_1, type: mooring, mooring: cable_1, interval: 0.1}
  - {name: cable_2, type: mooring, mooring: cable_2, interval: 0.1}
  - {name: wave, type: gauge, position: [180.0, 0.0], interval: 0.1}

checkpoint:
  interval: 10.0
  keep: 2
