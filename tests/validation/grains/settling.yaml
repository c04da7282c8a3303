# A 1 mm glass sphere settling in water (issue 16 validation 1; VALIDATION.md section 11):
#   a grain of density 2500 released at rest in water at rest (rho 998.2, mu 1.002e-3)
#   reaches the Schiller-Naumann terminal velocity 0.14607 m/s (Re 145.5) within 5 %.
# The grain is unresolved (d / dx = 1/4 and 1/3): it feels the fluid through the drag
#   of the sampled velocity and the buoyancy of the sampled pressure gradient, and the
#   fluid takes the reaction (physics/dispersed.py). h = 1.5 dx (the default) as in the
#   hydrostatic tank (at 1.3 dx the column at rest holds a pressure gradient 2 % above rho g).
# Softened grain (E = 1e7 Pa): the grain touches nothing, the stiffness only sets its
#   sub-step.
# Resolution: spacing 0.004 (default suite) and 0.003; expected runtime about 20 s and 1 min.
# Look at: the grain's vertical velocity against time (grains_bench.run_settling).
name: grain_settling
dimensions: 3
domain:
  min: [-0.02, -0.02, -0.02]
  max: [0.06, 0.06, 0.1]
particles:
  spacing: 0.004
gravity: [0.0, 0.0, -9.81]
materials:
  water: {type: fluid, density: 998.2, viscosity: 1.002e-3, sound_speed: 10.0}
  glass: {type: grain, density: 2500.0, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
          restitution: 0.5, friction: 0.3}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.04, 0.04, 0.072]}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: box, min: [0.0, 0.0, 0.0], max: [0.04, 0.04, 0.08]}
    open_faces: ["+z"]
  - name: sphere
    role: grains
    material: glass
    shape: {type: sphere, center: [0.02, 0.02, 0.06], radius: 0.001}
    count: 1
    diameter: 0.001
time:
  end: 0.25
  cfl: 0.25
output:
  interval: 0.05
