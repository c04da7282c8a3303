# Energy conservation: a closed box with adiabatic walls (the default) holding water at
#   rest, the left half at 350 K and the right half at 290 K. Heat flows from the hot to
#   the cold half and nothing leaves, so sum m H must stay constant to round-off
#   (the conduction pair term is antisymmetric; physics/thermal.py).
# Numerics: the defaults; no gravity (the fluid stays at rest).
# Expected runtime: a few seconds.
# Look at: the totals probe's thermal_energy and heat_into_walls.
name: energy_box
description: Closed adiabatic box, hot and cold halves
dimensions: 2
domain:
  min: [-0.05, -0.05]
  max: [0.25, 0.15]
particles:
  spacing: 0.01
gravity: [0.0, 0.0]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 1.0
    thermal: {conductivity: 600.0, specific_heat: 4200.0}
bodies:
  - name: hot
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.1, 0.1]}
    initial: {temperature: 350.0}
  - name: cold
    role: fluid
    material: water
    shape: {type: box, min: [0.1, 0.0], max: [0.2, 0.1]}
    initial: {temperature: 290.0}
  - name: box
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.2, 0.1]}
time:
  end: 20.0
output:
  interval: 5.0
  fields: [temperature]
probes:
  - {name: totals, type: totals}
