# yaml-language-server: $schema=../schemas/case.schema.json
#
# Buoyant pellets drawn down in a stirred tank (3D): a 1 m diameter tank of water, 0.8 m
# deep, stirred by a four-blade paddle impeller (0.4 m across, blades 0.22 m tall and 0.12 m thick) at 200
# rpm, centred 0.25 m above the floor; 1.5 kg of polymer pellets (16 mm x 25 mm cylinders,
# density 950: they float) start in a layer under the surface. The impeller's swirl and
# its vortex draw the pellets down into the tank.
# Reproduces: the seed's mixing tank (issue 16): "a 200 rpm impeller sucks down buoyant
#   pellets (16 mm x 25 mm, 1.5 kg in all)". Qualitative: no reference data.
# Model: the pellets are rods of three 16 mm spheres (grains, physics/grains.py) with
#   the cylinder's mass and inertia, Hertz-Mindlin contacts (softened, E = 1e7 Pa),
#   coupled to the water by drag (Di Felice, physics/dispersed.py) and buoyancy from the
#   water's pressure gradient; the water takes the reaction. The impeller is a rotating
#   wall body; the pellets touch it through its wall particles (and their velocity).
# Size (coarse default, spacing 0.04 m: the pellets are 0.4 spacings across, as an
#   unresolved coupling needs): 9,252 water and 10,804 wall particles, 314 pellets.
# Expected runtime: 852 s to t = 2 s (7,861 steps) with 1 numba thread on a busy 2-core
#   machine (docs/gallery/README.md has the pictures).
# Production resolution: `--set particles.spacing=0.02` (8x the particles, 2x the steps;
#   the pellets 0.8 spacings across: still unresolved).
# Look at: runs/mixing_tank_pellets_3d/mixing_tank_pellets_3d.pvd, the pellets (part 1,
#   the *_grains_* files; colour by velocity) and the water (part 0); probes/totals.csv.
name: mixing_tank_pellets_3d
description: Buoyant pellets drawn down by a 200 rpm impeller in a 1 m stirred tank
dimensions: 3

domain:
  min: [-0.6, -0.6, -0.1]
  max: [0.6, 0.6, 1.1]

particles:
  spacing: 0.04
  smoothing_ratio: 1.3
  kernel: wendland_c2

gravity: [0.0, 0.0, -9.81]

materials:
  water:
    type: fluid
    density: 998.2
    viscosity: 1.002e-3
    reference_velocity: 4.5     # the blade tips move at 4.2 m/s
  pellet:
    type: grain
    density: 950.0
    youngs_modulus: 1.0e7
    poisson_ratio: 0.3
    restitution: 0.5
    friction: 0.3

bodies:
  - name: water
    role: fluid
    material: water
    shape:
      type: difference
      shapes:
        - {type: cylinder, center: [0.0, 0.0, 0.4], axis: [0.0, 0.0, 1.0], radius: 0.5, length: 0.8}
        - &impeller
          type: union
          shapes:
            - {type: box, min: [-0.2, -0.06, 0.14], max: [0.2, 0.06, 0.36]}
            - {type: box, min: [-0.06, -0.2, 0.14], max: [0.06, 0.2, 0.36]}
            - {type: cylinder, center: [0.0, 0.0, 0.65], axis: [0.0, 0.0, 1.0], radius: 0.06, length: 0.7}
    initial: {hydrostatic: true}
  - name: tank
    role: wall
    shape: {type: cylinder, center: [0.0, 0.0, 0.5], axis: [0.0, 0.0, 1.0], radius: 0.5, length: 1.0}
    fluid_side: inside
  - name: impeller
    role: wall
    shape: *impeller
    fluid_side: outside
    motion: {type: rotation, center: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], rpm: 200.0}
  - name: pellets
    role: grains
    material: pellet
    shape: {type: cylinder, center: [0.0, 0.0, 0.72], axis: [0.0, 0.0, 1.0], radius: 0.44, length: 0.12}
    total_mass: 1.5
    diameter: 0.016
    length: 0.025
    seed: 1

time:
  end: 2.0
  cfl: 0.25

output:
  interval: 0.05
  fields: [velocity, pressure]

probes:
  - {name: totals, type: totals, interval: 0.01}
