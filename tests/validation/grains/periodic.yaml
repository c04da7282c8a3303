# Coupled momentum in a fully periodic box (issue 16 validation 4): water at rest fills
#   a periodic cube with 40 glass grains of 2 mm; gravity acts on the grains only (the
#   runner, grains_bench.run_periodic_momentum, gives the grain module g = -9.81 z and
#   the case none). Drag and the pressure gradient take momentum from the grains and
#   give it to the water, so the total momentum of water plus grains is t times the
#   grains' weight, to round-off.
# Expected runtime: about 20 s.
name: grain_periodic
dimensions: 3
domain:
  min: [0.0, 0.0, 0.0]
  max: [0.03, 0.03, 0.03]
  periodic: [true, true, true]
particles:
  spacing: 0.0025
gravity: [0.0, 0.0, 0.0]
materials:
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 5.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.3}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.03, 0.03, 0.03]}
  - name: grains
    role: grains
    material: glass
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.03, 0.03, 0.03]}
    count: 40
    diameter: 0.002
    seed: 7
time:
  end: 0.05
output:
  interval: 0.01
