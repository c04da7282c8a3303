# yaml-language-server: $schema=../../../schemas/case.schema.json
# Taylor bar impact (VALIDATION.md 7c; the copper set-up of SPHinXsys
# tests/3d_examples/test_3d_taylor_bar, ref. doi 10.1007/s40571-019-00277-6): a copper
# cylinder, length L0 = 32.4 mm, radius 3.2 mm, hits a rigid floor along its axis at
# 227 m/s. rho = 8930 kg/m^3, E = 117 GPa, nu = 0.35 (K = 130 GPa, G = 43.3 GPa,
# c_l = sqrt((K + 4 G / 3) / rho) = 4586 m/s), von Mises with sigma_y0 = 0.4 GPa and
# linear hardening H = 0.1 GPa. The bar starts touching the floor (its first row half a
# spacing above z = 0, where the wall contact of physics/solid.py begins); the floor is a
# frictionless wall, gravity off. No measured final geometry was found (VALIDATION.md):
# the final length and the footprint (the largest radius at the impact end) are reported,
# not asserted. Look at: the plastic strain (a mushroom at the foot), the bar's momentum
# against the impulse of the floor, the kinetic energy decaying to rest.
# Resolution: dx = 0.4 mm (8 particles across the radius, 1.7e4 solid and 1.5e4 wall
# particles), coarse --set particles.spacing=0.0008 (4 across, 2.1e3 and 1.7e3). The
# elastic round trip 2 L0 / c_l is 14 us; the bar stops and leaves the floor after
# 65 us (coarse) to 75 us (fine); SPHinXsys runs to 100 us, as here.
# Runtime: dt = cfl h / (c_l + |v|) = 2.7e-8 s at 0.4 mm, 3.7e3 steps: 9 min on one
# core; coarse 1.8e3 steps, 15 s.
name: taylor_bar
description: Taylor bar, copper at 227 m/s onto a rigid floor (SPHinXsys set-up)
dimensions: 3
domain: {min: [-0.012, -0.012, -0.004], max: [0.012, 0.012, 0.04]}
particles: {spacing: 0.0004}
gravity: [0.0, 0.0, 0.0]
materials:
  copper:
    type: solid
    density: 8930.0
    youngs_modulus: 1.17e11
    poisson_ratio: 0.35
    plasticity: {yield_stress: 4.0e8, hardening: 1.0e8}
bodies:
  - name: floor
    role: wall
    # 2.4 mm thick: three layers at the coarse spacing, the kernel support behind the face
    shape: {type: box, min: [-0.01, -0.01, -0.0024], max: [0.01, 0.01, 0.0]}
    fluid_side: outside
  - name: bar
    role: solid
    material: copper
    shape: {type: cylinder, center: [0.0, 0.0, 0.0162], axis: [0.0, 0.0, 1.0], radius: 0.0032, length: 0.0324}
    initial: {velocity: [0.0, 0.0, -227.0]}
numerics:
  # the default, named because solid_bench.run_taylor_bar sums the floor's impulse with
  # this integrator's one rate evaluation per step (at the middle of the step)
  integrator: predictor_corrector
time: {end: 1.0e-4, cfl: 0.25}
output:
  interval: 2.0e-6
  fields: [velocity, pressure, stress, von_mises, plastic_strain]
probes:
  - {name: length, type: extent, material: copper, axis: z, interval: 1.0e-7}
  - {name: energy, type: totals, interval: 1.0e-7}
