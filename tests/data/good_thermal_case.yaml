# A small valid 2D case with every key of heat, solidification and rheology; the
# thermal bad cases (bad_cases/__init__.py) mutate it.
name: good_thermal_case
description: test fixture (heat, phase change, viscosity laws)
dimensions: 2
domain: {min: [-0.1, -0.1], max: [1.1, 1.1]}
particles: {spacing: 0.02}
gravity: [0.0, -9.81]
materials:
  aluminium:
    type: fluid
    density: 2385.0
    sound_speed: 60.0
    viscosity: {law: arrhenius, reference: 1.3e-3, reference_temperature: 933.0, activation_temperature: 2000.0, max: 1.0}
    thermal: {conductivity: 90.0, specific_heat: 1180.0}
    phase_change:
      latent_heat: 3.97e5
      solidus: 913.0
      liquidus: 933.0
      solid_fraction: linear
      mushy_viscosity_factor: 1.0e3
      rigid_above: 0.99
  alloy:
    type: fluid
    density: 2600.0
    sound_speed: 60.0
    viscosity: {law: table, of: temperature, file: property_tables/mu_of_T.csv}
    thermal: {conductivity: 120.0, specific_heat: {file: property_tables/c_of_T.csv}}
    phase_change: {latent_heat: 3.9e5, solidus: 880.0, liquidus: 920.0, solid_fraction: {file: property_tables/fs_of_T.csv}}
  paste:
    type: fluid
    density: 1500.0
    reference_velocity: 2.0
    viscosity: {law: herschel_bulkley, consistency: 0.5, index: 0.6, yield_stress: 5.0, min: 1.0e-3, max: 10.0}
bodies:
  - {name: melt, role: fluid, material: aluminium, shape: {type: box, min: [0.0, 0.0], max: [0.2, 0.2]}, initial: {temperature: 943.0}}
  - {name: blob, role: fluid, material: alloy, shape: {type: sphere, center: [0.5, 0.5], radius: 0.05}, initial: {temperature: "930 + 10*y"}}
  - {name: dollop, role: fluid, material: paste, shape: {type: sphere, center: [0.8, 0.5], radius: 0.05}}
  - name: die
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0, 1.0]}
    open_faces: ["+y"]
    thermal: {conductivity: 30.0, specific_heat: 500.0, density: 7800.0, initial_temperature: 473.0, depth: 0.02}
  - {name: chill, role: wall, shape: {type: sphere, center: [0.3, 0.8], radius: 0.05}, fluid_side: outside, thermal: {temperature: 473.0}}
  - {name: lid, role: wall, shape: {type: sphere, center: [0.6, 0.8], radius: 0.05}, fluid_side: outside, thermal: {heat_transfer_coefficient: 2.0e3, temperature: 473.0}}
  - {name: pin, role: wall, shape: {type: sphere, center: [0.9, 0.8], radius: 0.05}, fluid_side: outside, thermal: {adiabatic: true}}
inlets:
  - {name: gate, material: aluminium, temperature: 943.0, shape: {type: box, min: [0.0, 0.6], max: [0.0, 0.7]}, velocity: [1.0, 0.0], stop: 0.05}
time: {end: 0.1}
output: {interval: 0.02, fields: [velocity, pressure, temperature, enthalpy, solid_fraction, viscosity, shear_rate]}
probes:
  - {name: t_core, type: point, position: [0.1, 0.1], fields: [temperature, solid_fraction, viscosity, shear_rate]}
  - {name: all, type: totals}
