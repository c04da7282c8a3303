# yaml-language-server: $schema=../schemas/case.schema.json
#
# Transfer chute for a cohesive slurry (2D): a thick mineral slurry (a Bingham fluid,
# 1600 kg/m^3, plastic viscosity 0.5 Pa s, yield stress 1000 Pa) falls from a feed spout
# onto an inclined chute plate (25 degrees, 2.6 m long, with a back plate at its top),
# runs down it onto the floor of a receiving bin and against the bin's end wall. Feed
# stops at t = 2 s; the run goes on to t = 5 s. What the yield stress does: the slurry
# comes to rest in the bin (kinetic energy down from 1.8 kJ at 2 s to 5.5 J at 5 s) with
# its surface almost level, 0.27 m deep at the chute's foot and 0.23 m at the end wall,
# which its bulk reaches only at 3.1 s. (A layer thinner than tau_y / (rho g sin 25)
# = 0.15 m would be held on the chute plate; here the 5-particle stream slides off it:
# at 5 s a tail 0.05 m thick is still on the lower chute, sliding at 0.3 m/s.)
# Reproduces: "SPH model of conveyor transfer chute for slurry/fine particulates" in
#   P. W. Cleary, "Large scale industrial and geophysical flow modelling" (CSIRO;
#   /work/shared/seed/000_9ccd1cf82e0c20e0.txt): "Interested in flow of fine material
#   (eg. alumina) and high cohesive, sticky materials (eg. mud). Both are best
#   represented as a pseudo-fluid ... Next step is to add suitable material rheology".
#   Simplified: 2D, one straight inclined plate in place of the chute's hood and spoon,
#   a fixed bin in place of the receiving belt, no air, no particulate phase.
# Rheology: Bingham, Papanastasiou-regularised, mu = mu_p + tau_y (1 - exp(-m gdot)) /
#   gdot with m = 1 s: unyielded slurry is a very viscous liquid of mu_p + tau_y m
#   = 1000 Pa s that creeps (at shear rates up to about 1/m = 1 1/s), it does not stop
#   dead. A larger m holds better, but the viscous step limit follows the largest
#   viscosity (h^2 rho / (24 mu) = 6.0e-5 s here, two fifths of the CFL step): the step
#   falls in proportion to m, and as spacing^2.
# Scheme: the default (Wendland C2, h = 1.5 dx = 0.03 m, particle shifting on).
# Size: spacing 0.02 m; 1,510 slurry particles (all from the spout: 0.2 m at 1.5 m/s for
#   2 s), 1,242 wall particles (753 chute, 489 bin).
# Expected runtime: about 2 minutes to t = 5 s (126 s measured, 82,175 steps, with 1
#   numba thread on a 2-core machine shared with another job; numba compile excluded).
# Production resolution: `sphcli run cases/slurry_chute_2d.yaml --set particles.spacing=0.01`
#   (4x the particles, 4x the steps: the viscous limit goes as spacing^2; about 30 min).
# Look at: the velocity field (`sphcli postprocess render runs/slurry_chute_2d --field
#   velocity`): the stream on the chute, the sheet along the bin floor, the slurry at
#   rest at the end; the viscosity field (`--field viscosity`): low (about 100 Pa s) where
#   the slurry is sheared, near mu_p + tau_y m = 1000 Pa s where it is unyielded;
#   probes/slurry.csv (kinetic energy); probes/front.csv (max: the toe, but from 1.3 s
#   the clump of four particles thrown ahead to the end wall).
name: slurry_chute_2d
description: A Bingham slurry down an inclined transfer chute onto a floor (yield stress holds a heap)
dimensions: 2

domain:
  min: [-0.6, -0.3]
  max: [4.7, 2.0]

particles:
  spacing: 0.02
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  slurry:
    type: fluid
    density: 1600.0
    viscosity: {law: bingham, plastic_viscosity: 0.5, yield_stress: 1000.0, regularisation: 1.0}
    reference_velocity: 5.0    # c_s = 50 m/s: the slurry falls about 1.7 m, to about 5 m/s

bodies:
  - name: chute              # a 0.1 m thick plate at 25 degrees, down to the floor, with a back plate
    role: wall
    shape:
      type: union
      shapes:
        - {type: polygon, points: [[-0.2, 1.2], [2.2, 0.081], [2.2, -0.02], [-0.2, 1.1]]}
        - {type: box, min: [-0.3, 1.1], max: [-0.2, 1.7]}
    fluid_side: outside
  - name: bin                # the receiving bin: floor and end wall (bottom and +x faces of a box)
    role: wall
    shape: {type: box, min: [2.0, 0.0], max: [4.4, 0.8]}
    open_faces: ["+y", "-x"]

inlets:
  - name: spout              # feed spout 0.55 m above the chute's top end
    material: slurry
    shape: {type: box, min: [0.0, 1.6], max: [0.2, 1.6]}
    velocity: [0.0, -1.5]
    start: 0.0
    stop: 2.0

time:
  end: 5.0
  cfl: 0.25

output:
  directory: runs/slurry_chute_2d
  interval: 0.1
  fields: [velocity, pressure, viscosity, shear_rate, material]

probes:
  - {name: slurry, type: totals, material: slurry, interval: 0.02}
  - {name: front, type: extent, material: slurry, axis: x, interval: 0.02}

checkpoint:
  interval: 1.0
  keep: 2

numerics:
  artificial_viscosity: 0.05
