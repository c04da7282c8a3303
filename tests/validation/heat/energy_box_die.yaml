# Energy conservation with a conducting die: the closed box of energy_box.yaml, its walls
#   a steel die 0.03 m deep at 300 K. Fluid and die exchange heat and nothing leaves the
#   pair, so sum m H of the fluid plus sum rho_die V c T of the die stays constant to
#   round-off, and heat_into_walls equals the die's gain.
# Numerics: the defaults; no gravity (the fluid stays at rest).
# Expected runtime: a few seconds.
# Look at: temperature of fluid and die.
name: energy_box_die
description: Closed box whose walls are a conducting die (heat shared, none lost)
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
    thermal: {conductivity: 50.0, specific_heat: 500.0, density: 7800.0, initial_temperature: 300.0, depth: 0.03}
time:
  end: 20.0
output:
  interval: 5.0
  fields: [temperature]
probes:
  - {name: totals, type: totals}
