# A small heated pour for the restart test (tests/regression/test_restart_heat.py):
#   hot metal with a phase change falls into a tank whose floor is a conducting die,
#   one side wall held cold, the other exchanging heat, and an inlet feeding more hot
#   metal. Every thermal wall kind, frozen particles and an inlet temperature in one run.
name: heated_pour_2d
dimensions: 2
domain:
  min: [-0.05, -0.08]
  max: [0.35, 0.30]
particles:
  spacing: 0.01
gravity: [0.0, -9.81]
materials:
  metal:
    type: fluid
    density: 2400.0
    viscosity: 1.0e-3
    sound_speed: 20.0
    thermal: {conductivity: 2000.0, specific_heat: 1000.0}
    phase_change: {latent_heat: 2.0e4, solidus: 900.0, liquidus: 920.0, rigid_above: 0.9}
bodies:
  - name: column
    role: fluid
    material: metal
    shape: {type: box, min: [0.0, 0.0], max: [0.08, 0.16]}
    initial: {temperature: "925 + 10 * y"}
  - name: floor
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.3, 0.25]}
    open_faces: ["+y", "-x", "+x"]
    thermal: {conductivity: 5000.0, specific_heat: 500.0, density: 7800.0,
              initial_temperature: 500.0, depth: 0.05}
  - name: left
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.3, 0.25]}
    open_faces: ["+y", "-y", "+x"]
    thermal: {temperature: 400.0}
  - name: right
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.3, 0.25]}
    open_faces: ["+y", "-y", "-x"]
    thermal: {heat_transfer_coefficient: 5.0e4, temperature: 300.0}
inlets:
  - name: spout
    material: metal
    shape: {type: box, min: [0.2, 0.2], max: [0.24, 0.2]}
    velocity: [0.0, -1.0]
    temperature: 940.0
    stop: 0.05
time:
  end: 0.1
output:
  interval: 0.02
  fields: [velocity, temperature, solid_fraction, enthalpy]
probes:
  - {name: totals, type: totals}
  - {name: hot_spot, type: point, position: [0.04, 0.02], fields: [temperature, solid_fraction]}
