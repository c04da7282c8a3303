# yaml-language-server: $schema=../schemas/case.schema.json
#
# Breaking a window (3D): a steel ball (radius 8 mm) hits a glass pane 0.2 m x 0.2 m x
# 6 mm at its centre at 100 m/s; the pane is clamped along its four edges (a 4 mm frame).
# Reproduces: "Breaking a Window" in P. W. Cleary, "Large scale industrial and
#   geophysical flow modelling" (CSIRO; seed): "SPH elastic solid. Brittle damage. Able
#   to predict radial cracking. Central pulverisation."
# Material: soda-lime glass (rho 2500, E 70 GPa, nu 0.22; c_l = 5,650 m/s) with Weibull
#   flaws m = 6 and k = 7.0e22 m^-3, chosen so that the weakest flaw of the pane (V =
#   2.4e-4 m^3) opens at 50 MPa (eps_min = 50 MPa / (K + 4G/3) = 6.3e-4), a typical
#   strength of annealed glass; the ball is elastic steel. The seed gives no dimensions:
#   these are ours.
# Resolution: dx = 2 mm puts 3 particles across the pane: enough for the membrane and
#   through-thickness tension that cracks glass, not for its bending stiffness (a plate 4
#   particles thick bends 1.6 times too far at the default scheme, issue 13's note), so
#   the pane is too compliant and the crack pattern, not the ball's rebound, is the
#   result.
# Runtime: dt = cfl h / c_l = 1.1e-7 s, 30,300 particles, 1,100 steps to 120
#   microseconds: 1.5 minutes on 1 thread.
# Look at: damage on the pane's mid-plane (scripts/plot_solid_section.py --field damage
#   --section z=0.001) at 20, 60 and 120 microseconds. Measured: the centre is
#   pulverised and the ball perforates the pane, leaving a hole of its own size in a
#   fully damaged square zone 3-4 cm across by 120 microseconds; short radial cracks,
#   1-2 cm, leave its corners along the lattice diagonals. The long radial cracks of a
#   real pane (the seed's picture) are not there: they open on the pane's back face
#   under the bending that the 3-particle pane does not carry (see Resolution), and
#   their directions follow the lattice, not the pane. At 30 m/s only the 2 cm under
#   the ball is damaged by 60 microseconds.
name: window_impact_3d
description: Steel ball at 100 m/s onto a clamped glass pane, Grady-Kipp damage
dimensions: 3

domain:
  min: [-0.11, -0.11, -0.02]
  max: [0.11, 0.11, 0.03]

particles:
  spacing: 0.002
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0, 0.0]

materials:
  glass:
    type: solid
    density: 2500.0
    youngs_modulus: 7.0e10
    poisson_ratio: 0.22
    damage: {weibull_k: 7.0e22, weibull_m: 6.0, seed: 2}
  steel:
    type: solid
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3

bodies:
  - name: pane
    role: solid
    material: glass
    shape: {type: box, min: [-0.1, -0.1, -0.002], max: [0.1, 0.1, 0.004]}   # 3 lattice layers
    held:
      - region: {type: box, min: [-0.11, -0.11, -0.01], max: [-0.096, 0.11, 0.01]}
      - region: {type: box, min: [0.096, -0.11, -0.01], max: [0.11, 0.11, 0.01]}
      - region: {type: box, min: [-0.11, -0.11, -0.01], max: [0.11, -0.096, 0.01]}
      - region: {type: box, min: [-0.11, 0.096, -0.01], max: [0.11, 0.11, 0.01]}
  - name: ball
    role: solid
    material: steel
    shape: {type: sphere, center: [0.0, 0.0, 0.0135], radius: 0.008}
    initial:
      velocity: [0.0, 0.0, -100.0]

time:
  end: 1.2e-4
  cfl: 0.25

output:
  directory: runs/window_impact_3d
  interval: 5.0e-6
  fields: [velocity, stress, von_mises, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 1.0e-6}

checkpoint:
  interval: 6.0e-5
  keep: 2
