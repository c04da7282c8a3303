# yaml-language-server: $schema=../schemas/case.schema.json
#
# Hypervelocity impact of a projectile onto a thin target plate (2D, plane strain): an
# aluminium disc 5 mm across hits a glass plate 3 mm thick and 60 mm wide, held at its
# two ends, at 1 km/s (at 2 km/s the whole plate between the clamps is pulverised by
# 15 microseconds and no crack pattern is left to see).
# Reproduces: "Hypervelocity Impact of a projectile onto a thin target plate" and
#   "Dynamic crack propagation" in P. W. Cleary, "Large scale industrial and geophysical
#   flow modelling" (CSIRO; seed), which shows the collision configuration in mm and the
#   cracks running out from the impact: a crater and spall where the disc strikes, and
#   cracks that run through the plate ahead of it, outward along the plate at the crack
#   speed. The seed's dimensions are not legible in the source: these are ours.
# Materials: the disc is aluminium (rho 2700, K 76 GPa, G 26 GPa, yield 300 MPa, linear
#   hardening 1 GPa); the plate is soda-lime glass (rho 2500, E 70 GPa, nu 0.22; c_l =
#   5,650 m/s) with Weibull flaws m = 6 and k = 9.3e22 m^-3, chosen so that the weakest
#   flaw of the plate (V = 1.8e-4 m^3) opens at 50 MPa (eps_min = 50 MPa / (K + 4G/3) =
#   6.3e-4), a typical
#   strength of annealed glass; crack speed 0.4 c_l = 2,300 m/s.
# Simplified: the linear equation of state P = c0^2 (rho - rho0) instead of a shock
#   equation of state (Tillotson, Mie-Gruneisen): at 1 km/s the impact pressure, about
#   rho c v / 2 = 7 GPa, is within the range where the linear estimate holds to tens of
#   per cent; no heating.
# Runtime: dt = cfl h / (c_l + v) = 1.1e-8 s at dx = 0.25 mm, 3,200 particles, 1,900 steps
#   to 20 microseconds: seconds.
# Look at: damage at 3, 8 and 20 microseconds (gallery). Measured: the disc punches a
#   plug out of the plate, which leaves as a shell of fully damaged fragments around the
#   intact disc; the damage runs along the plate from the crater, 12 mm each way by 8
#   microseconds (c_g t = 18 mm), and the wave reflected at the clamps damages the
#   plate next to them by 20 microseconds.
name: hypervelocity_plate_2d
description: Aluminium disc onto a thin glass plate at 1 km/s, Grady-Kipp damage
dimensions: 2

domain:
  min: [-0.04, -0.03]
  max: [0.04, 0.03]

particles:
  spacing: 0.00025
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0]

materials:
  aluminium:
    type: solid
    density: 2700.0
    bulk_modulus: 7.6e10
    shear_modulus: 2.6e10
    plasticity: {yield_stress: 3.0e8, hardening: 1.0e9}
  glass:
    type: solid
    density: 2500.0
    youngs_modulus: 7.0e10
    poisson_ratio: 0.22
    damage: {weibull_k: 9.3e22, weibull_m: 6.0, seed: 5}

bodies:
  - name: plate
    role: solid
    material: glass
    shape: {type: box, min: [-0.03, -0.0015], max: [0.03, 0.0015]}
    held:
      - region: {type: box, min: [-0.031, -0.002], max: [-0.028, 0.002]}
      - region: {type: box, min: [0.028, -0.002], max: [0.031, 0.002]}
  - name: projectile
    role: solid
    material: aluminium
    shape: {type: sphere, center: [0.0, 0.0043], radius: 0.0025}
    initial:
      velocity: [0.0, -1000.0]

time:
  end: 2.0e-5
  cfl: 0.25

output:
  directory: runs/hypervelocity_plate_2d
  interval: 1.0e-6
  fields: [velocity, stress, von_mises, plastic_strain, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 2.5e-7}

checkpoint:
  interval: 1.0e-5
  keep: 2
