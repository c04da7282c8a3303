# Bubbles in water restart bit for bit (tests/regression/test_restart_bubbles.py): a
#   small 2D tank with a sparger near the floor (dense enough that bubbles merge and
#   bounce at once), a shallow emitter whose bubbles reach the surface and leave within
#   the run, and nucleation on a heater block on the floor; breakup above We = 2.
name: bubbles_restart
dimensions: 2
domain:
  min: [-0.03, -0.03]
  max: [0.13, 0.15]
particles:
  spacing: 0.005
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 998.2, viscosity: 1.002e-3, sound_speed: 10.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.08]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.12]}
    open_faces: ["+y"]
  - name: heater
    role: wall
    shape: {type: box, min: [0.07, 0.0], max: [0.09, 0.01]}
    fluid_side: outside
bubbles:
  gas: {density: 1.2, surface_tension: 0.0728}
  emitters:
    - {name: sparger, region: {type: box, min: [0.02, 0.01], max: [0.04, 0.015]},
       rate: 3000.0, diameter: 2.0e-3}
    - {name: shallow, region: {type: box, min: [0.04, 0.07], max: [0.06, 0.075]},
       rate: 500.0, diameter: 1.5e-3, start: 0.01}
  nucleation: [{body: heater, rate_per_area: 20000.0, diameter: 1.0e-3}]
  coalescence: true
  breakup_weber: 2.0
  seed: 3
time:
  end: 0.1
output:
  interval: 0.01
probes:
  - {name: totals, type: totals, interval: 0.005}
