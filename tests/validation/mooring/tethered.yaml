# A buoyant box held under water by a taut vertical tendon (issue 15 validation 5): a
# 0.2 m x 0.2 m box of density 500 with its centre 0.5 m deep in 1 m of water, on a
# tendon (EA = 7700 N, one cable per metre) from an anchor on the floor to the middle
# of its bottom. At rest the tendon holds buoyancy minus weight,
# (rho_w - rho_b) g V = 500 x 9.81 x 0.04 = 196.2 N per metre, less the rope's small
# net buoyancy.
# Scheme: the defaults (h = 1.5 dx). This is a static load, and at h = 1.3 dx (the
#   default before session 11) the SPH gradient of Wendland C2 reads a linear field 2.6 % low on a lattice, so the
#   water at rest holds that much extra pressure and the tendon reads +2.3 % at dx 0.02
#   (200.79 N) and +1.2 % at dx 0.01 (198.54 N); at 1.5 dx, +0.008 % and +0.36 %.
# Resolution: spacing 0.02 (default suite), 0.01 in scripts/validate.py; to t = 2 s.
name: tethered_box
dimensions: 2
domain:
  min: [-0.1, -0.1]
  max: [1.1, 1.3]
particles:
  spacing: 0.02
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 40.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.0]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.2]}
    open_faces: ["+y"]
  - name: box
    role: rigid
    shape: {type: box, min: [0.4, 0.4], max: [0.6, 0.6]}
    density: 500.0
    constraints: {fixed: [rotation]}
moorings:
  - name: tendon
    body: box
    fairlead: [0.5, 0.4]
    anchor: [0.5, 0.0]
    length: 0.39
    youngs_modulus: 9.8e7
    diameter: 0.01
    mass_per_length: 0.1
    segments: 10
time:
  end: 2.0
output:
  interval: 0.1
probes:
  - {name: box, type: body, body: box, interval: 0.005}
  - {name: tendon, type: mooring, mooring: tendon, interval: 0.005}
