# A packed bed at rest (issue 16 validation 6): 150 grains of 4 mm (Hertz-Mindlin,
#   e = 0.5, mu = 0.5, rolling friction 0.05) poured from random places in a 24 x 24 mm
#   box settle under gravity into a bed; after it has come to rest (t > 0.6 s) no grain
#   creeps faster than 1e-3 diameters per second (grains_bench.run_packed_bed). No fluid.
#   Measured: 1.7e-10 d/s; the fastest grain moves at 4.5e-7 m/s at t = 0.35 s, 1e-12 m/s
#   at 0.6 s and 3e-14 m/s at the end (the rolling friction of Ai et al.'s model C; the
#   constant torque of their model A left grains flipping their spin every grain step
#   and the bed creeping at 3.5e-3 d/s).
# Rolling friction: ideal spheres (mu_r = 0) on a flat floor roll for ever; a grain of
#   this bed does (0.12 d/s at t = 1 s), so the bed is of real, not ideal, spheres.
# Expected runtime: about 15-20 s (70-90 s on a cold numba cache).
name: grain_bed
dimensions: 3
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.034, 0.034, 0.07]
particles:
  spacing: 0.002
gravity: [0.0, 0.0, -9.81]
materials:
  # unused (no fluid body): its sound speed sets the step the grains are sub-stepped in
  water: {type: fluid, density: 1000.0, viscosity: 1.0e-3, sound_speed: 1.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.5, rolling_friction: 0.05}
bodies:
  - name: box
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.024, 0.024, 0.06]}
    open_faces: ["+z"]
  - name: bed
    role: grains
    material: glass
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.024, 0.024, 0.05]}
    count: 150
    diameter: 0.004
    seed: 3
time:
  end: 1.0
  dt_max: 1.0e-3
output:
  interval: 0.1
