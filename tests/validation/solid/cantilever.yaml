# yaml-language-server: $schema=../../../schemas/case.schema.json
# Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190:6641; the set-up of
# PySPH solid_mech/oscillating_plate.py and SPHinXsys test_2d_oscillating_beam;
# VALIDATION.md 7a). A plate L = 0.2 m free length, H = 0.02 m thick (plane strain),
# clamped over its root x < 0 (0.05 m, a held region), starts with the first bending
# mode's velocity v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,
# kL = 1.875, k = kL / L, M = sin kL + sinh kL, N = cos kL + cosh kL,
# Q = 2 (cos kL sinh kL - sin kL cosh kL), c0 = sqrt(K / rho) = 57.027 m/s, V_f = 0.01
# (tip speed 0.570 m/s, tip amplitude about 0.023 m: linear). Reference: the thin-plate
# period T = 0.25406 s (omega^2 = E H^2 k^4 / (12 rho (1 - nu^2))); SPH comes out a few
# per cent longer and converges toward it. Look at: the tip (probe `tip`, max y of the
# plate) against time, and the elastic/kinetic energy exchange (probe `energy`).
# Coarse: --set particles.spacing=0.004 (5 particles across; the root face at x = -0.05
# then falls on a lattice point and the clamp takes 13 columns, 0.052 m).
# Runtime: dt = cfl h / c_l = 1.0e-5 s at dx = 0.002 (c_l = 64.85 m/s), 1e5 steps of
# 1.25e3 particles to t = 1 s: minutes; coarse half the steps, a quarter the particles.
name: cantilever
description: Oscillating cantilever plate, Gray et al. (2001), V_f = 0.01
dimensions: 2
domain: {min: [-0.06, -0.1], max: [0.23, 0.12]}
particles: {spacing: 0.002}
gravity: [0.0, 0.0]
materials:
  plate:
    type: solid
    density: 1000.0
    youngs_modulus: 2.0e6
    poisson_ratio: 0.3975     # K = 3.2520e6 Pa, G = 7.1556e5 Pa
bodies:
  - name: plate
    role: solid
    material: plate
    # the root face half a fine spacing past -0.05, so no lattice point of 0.002 lies on it
    shape: {type: box, min: [-0.0505, 0.0], max: [0.2, 0.02]}
    held:
      - region: {type: box, min: [-0.06, -0.01], max: [0.0, 0.03]}   # clamped root, x < 0
    initial:
      velocity:
        - 0.0
        - >-
          0.01*sqrt(2.0e6/(3*(1 - 2*0.3975))/1000)
          * ((sin(1.875) + sinh(1.875))*(cos(9.375*max(x, 0)) - cosh(9.375*max(x, 0)))
          - (cos(1.875) + cosh(1.875))*(sin(9.375*max(x, 0)) - sinh(9.375*max(x, 0))))
          / (2*(cos(1.875)*sinh(1.875) - sin(1.875)*cosh(1.875)))
numerics:
  artificial_stress: 0.3
  solid_artificial_viscosity: 1.0
time: {end: 1.0, cfl: 0.25}
output:
  interval: 0.01
  fields: [velocity, pressure, density, stress, von_mises]
probes:
  - {name: tip, type: extent, material: plate, axis: y, interval: 0.0005}
  - {name: energy, type: totals, interval: 0.005}
checkpoint: {interval: 0.25}
