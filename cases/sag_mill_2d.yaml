# yaml-language-server: $schema=../schemas/case.schema.json
#
# Slurry in a rotating mill with pulp lifters (2D): a drum of radius 0.5 m with eight
# radial lifter bars (0.04 m thick, from r = 0.2 m to the shell), a third full of slurry,
# starts turning counter-clockwise at 30 rpm (71 % of the critical speed sqrt(g/R)).
# The lifters scoop the slurry out of the pool, carry it up in the chambers between them
# and release it as each chamber passes the vertical: it pours off the lifters' inner
# ends and falls across the middle of the mill back into the pool.
# Reproduces: "Slurry discharge from a SAG mill" in P. W. Cleary, "Large scale industrial
#   and geophysical flow modelling" (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt):
#   "slurry flows through the grate and is lifted by the radial pulp lifters, discharging
#   at nearly vertical positions". Simplified: no grate, no discharge trunnion (the
#   slurry released by a lifter falls back into the charge, it does not leave the mill),
#   no grinding media.
# Rheology: the slurry is NEWTONIAN here (1600 kg/m^3, 0.1 Pa s); the seed's "next step
#   is to add suitable material rheology" is cases/sag_mill_bingham_2d.yaml, the same
#   mill with a Bingham slurry (yield stress 100 Pa).
# Size: 2,124 slurry particles and 1,920 wall particles (shell and lifters, which turn
#   with the drum) at spacing 0.01 m (lifters 4 spacings thick).
# Expected runtime: about 5 minutes to t = 3 s, one and a half turns (315 s measured
#   with 1 numba thread on a busy 2-core machine; numba compile excluded).
# Production resolution: `sphcli run cases/sag_mill_2d.yaml --set particles.spacing=0.0025`
#   (16x the particles, 4x the steps); `--end 10` for five turns.
# Look at: the velocity field (runs/sag_mill_2d/sag_mill_2d.pvd, or `sphcli postprocess
#   render runs/sag_mill_2d --field velocity`): slurry lifted in the chambers and
#   released near the vertical; probes/drum.csv (the wall's torque: the power draw is
#   torque x omega); probes/slurry.csv (kinetic energy: periodic once the flow is steady).
name: sag_mill_2d
description: Slurry lifted and released by the radial pulp lifters of a rotating mill (Newtonian)
dimensions: 2

domain:
  min: [-0.6, -0.6]
  max: [0.6, 0.6]

particles:
  spacing: 0.01
  smoothing_ratio: 1.3
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  slurry:
    type: fluid
    density: 1600.0
    viscosity: 0.1           # Newtonian stand-in for the slurry's rheology
    reference_velocity: 3.0  # c_s = 30 m/s: slurry falls about 0.6 m, to about 3.4 m/s

bodies:
  - name: slurry
    role: fluid
    material: slurry
    shape:                   # the drum below y = -0.15 m (31 % of its area), lifters left out
      type: difference
      shapes:
        - {type: sphere, center: [0.0, 0.0], radius: 0.5}
        - {type: box, min: [-0.6, -0.15], max: [0.6, 0.6]}
        - &lifters
          type: union
          shapes:            # radial bars 0.04 m thick from r = 0.2 m out into the shell
            - {type: polygon, points: [[0.1924, 0.0581], [0.4881, 0.1805], [0.4728, 0.2175], [0.1771, 0.0950]]}
            - {type: polygon, points: [[0.0950, 0.1771], [0.2175, 0.4728], [0.1805, 0.4881], [0.0581, 0.1924]]}
            - {type: polygon, points: [[-0.0581, 0.1924], [-0.1805, 0.4881], [-0.2175, 0.4728], [-0.0950, 0.1771]]}
            - {type: polygon, points: [[-0.1771, 0.0950], [-0.4728, 0.2175], [-0.4881, 0.1805], [-0.1924, 0.0581]]}
            - {type: polygon, points: [[-0.1924, -0.0581], [-0.4881, -0.1805], [-0.4728, -0.2175], [-0.1771, -0.0950]]}
            - {type: polygon, points: [[-0.0950, -0.1771], [-0.2175, -0.4728], [-0.1805, -0.4881], [-0.0581, -0.1924]]}
            - {type: polygon, points: [[0.0581, -0.1924], [0.1805, -0.4881], [0.2175, -0.4728], [0.0950, -0.1771]]}
            - {type: polygon, points: [[0.1771, -0.0950], [0.4728, -0.2175], [0.4881, -0.1805], [0.1924, -0.0581]]}
    initial: {hydrostatic: true}
  - name: drum               # shell and lifters: one wall body, turning as one
    role: wall
    shape:
      type: difference
      shapes:
        - {type: sphere, center: [0.0, 0.0], radius: 0.5}
        - *lifters
    fluid_side: inside
    motion: {type: rotation, center: [0.0, 0.0], rpm: 30.0}

time:
  end: 3.0
  cfl: 0.25

output:
  directory: runs/sag_mill_2d
  interval: 0.05
  fields: [velocity, pressure, density, material]

probes:
  - {name: drum, type: body, body: drum, interval: 0.01}
  - {name: slurry, type: totals, material: slurry, interval: 0.01}

checkpoint:
  interval: 1.0
  keep: 2

numerics:
  artificial_viscosity: 0.05
