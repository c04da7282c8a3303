# A box hanging in air from a tendon (issue 15 validation 5): a 0.2 m x 0.2 m box of
# density 1000 (m = 40 kg per metre of depth) on a vertical tendon of unstretched
# length L = 1 m and EA = 6317 N (E = 8.043e7 Pa, d = 0.01 m; one cable per metre,
# width 1 m) anchored 1.03 m above its fairlead, released at rest: it bounces about its
# static stretch m g L / EA = 0.0621 m with the period 2 pi sqrt(m L / EA) = 0.5000 s.
# The cable's mass (0.01 kg) is 0.025 % of the body's. No fluid.
name: hanging_box
dimensions: 2
domain:
  min: [-0.5, -0.5]
  max: [0.5, 1.5]
particles:
  spacing: 0.02
gravity: [0.0, -9.81]
materials:
  air: {type: fluid, density: 1.2, viscosity: 1.8e-5, sound_speed: 10.0}
bodies:
  - name: box
    role: rigid
    shape: {type: box, min: [-0.1, -0.1], max: [0.1, 0.1]}
    density: 1000.0
moorings:
  - name: tendon
    body: box
    fairlead: [0.0, 0.1]
    anchor: [0.0, 1.13]
    length: 1.0
    youngs_modulus: 8.043e7
    diameter: 0.01
    mass_per_length: 0.01
    segments: 10
time:
  end: 1.6
output:
  interval: 0.1
probes:
  - {name: box, type: body, body: box, interval: 0.002}
  - {name: tendon, type: mooring, mooring: tendon, interval: 0.002}
