# yaml-language-server: $schema=../schemas/case.schema.json
#
# Slurry in a rotating mill with pulp lifters, Bingham rheology (2D): the Newtonian case
# cases/sag_mill_2d.yaml with the slurry given a yield stress. A drum of radius 0.5 m with
# eight radial lifter bars, a third full, turns counter-clockwise at 30 rpm; the lifters
# scoop the slurry up and release it as each chamber passes the vertical. With a yield
# stress of 100 Pa the released slurry leaves the lifters as coherent slabs and ribbons
# instead of the Newtonian case's spray of drops.
# Reproduces: "Slurry discharge from a SAG mill" in P. W. Cleary, "Large scale industrial
#   and geophysical flow modelling" (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt):
#   "slurry flows through the grate and is lifted by the radial pulp lifters, discharging
#   at nearly vertical positions", with the seed's "next step is to add suitable material
#   rheology". Simplified as the Newtonian case: no grate, no discharge trunnion, no
#   grinding media.
# Rheology: Bingham, Papanastasiou-regularised, plastic viscosity 0.1 Pa s (the Newtonian
#   case's viscosity), yield stress 100 Pa, m = 0.5 s: unyielded slurry is a liquid of
#   mu_p + tau_y m = 50 Pa s (it creeps at shear rates below about 1/m = 2 1/s). The
#   viscous step limit h^2 rho / (24 mu) = 2.3e-4 s stays above the CFL step (1e-4 s),
#   so the run costs what the Newtonian one does; a yield stress of 1000 Pa at m = 1 s
#   would make the step 20x smaller. A layer held on a vertical lifter face is
#   tau_y / (rho g) = 6 mm thick, below the spacing: the layers seen on the faces are one
#   or two particles.
# Size: 2,124 slurry particles and 1,920 wall particles (shell and lifters, turning with
#   the drum) at spacing 0.01 m.
# Expected runtime: about 70 s to t = 3 s (66 s measured, 31,071 steps, 1 numba thread
#   on a busy 2-core machine; numba compile excluded).
# Production resolution: `sphcli run cases/sag_mill_bingham_2d.yaml --set
#   particles.spacing=0.0025` (16x the particles; the viscous limit, 1.4e-5 s, then sets
#   the step, 7x smaller than now); `--end 10` for five turns.
# Look at: the velocity field against the Newtonian case's (`sphcli postprocess render
#   runs/sag_mill_bingham_2d --field velocity`); the viscosity field (`--field
#   viscosity`): near 50 Pa s inside the slabs carried in the chambers, a few Pa s in the
#   sheared streams; probes/drum.csv (torque: the power draw is torque x omega);
#   probes/slurry.csv (kinetic energy).
name: sag_mill_bingham_2d
description: A Bingham slurry lifted and released by the radial pulp lifters of a rotating mill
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
    viscosity: {law: bingham, plastic_viscosity: 0.1, yield_stress: 100.0, regularisation: 0.5}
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
  directory: runs/sag_mill_bingham_2d
  interval: 0.05
  fields: [velocity, pressure, viscosity, shear_rate, material]

probes:
  - {name: drum, type: body, body: drum, interval: 0.01}
  - {name: slurry, type: totals, material: slurry, interval: 0.01}

checkpoint:
  interval: 1.0
  keep: 2

numerics:
  artificial_viscosity: 0.05
