# yaml-language-server: $schema=../schemas/case.schema.json
#
# High pressure die casting of a coaster, coupled heat and flow (2D): liquid aluminium
# at 943 K (10 K above its liquidus) is shot at 4 m/s from a chamber through a 12 mm
# gate (5.3 m/s there) into a 90 mm disc cavity in a steel die preheated to 473 K. The
# jet crosses the disc, splashes on its far wall, runs back round both sides and the
# disc fills from the rim inwards round two voids (no air: voids are empty); inflow stops
# at t = 0.105 s with the cavity nearly full, the run at 0.12 s. The die conducts and
# heats up; the metal against it cools to its liquidus and below. Twin case:
# cases/hpdc_coaster_isothermal_2d.yaml, the same without heat, for the seed's
# comparison of the two fill patterns.
# Reproduces: "Coaster as a test case" in P. W. Cleary, "Large scale industrial and
#   geophysical flow modelling" (CSIRO; /work/shared/seed/000_9ccd1cf82e0c20e0.txt):
#   "Liquid Al temperature at inflow is +10 C superheat. Die has initial temperature of
#   200 C. Coupled thermal and flow / Isothermal". Simplified: 2D, the plan view of the
#   coaster (a disc; the real part's shape and gating are not in the seed), no air, no
#   vents or overflows. In 2D the coaster's two faces, through which the real thin part
#   loses most of its heat, are not there: only the rim and the gate cool the metal, so
#   at the end of filling almost all the metal is still liquid (solid_fraction up to
#   0.3 in the chamber's corners and a few rim particles, zero elsewhere). A side section
#   through the plate would have its faces, but a 3 mm section is 2 spacings at this
#   resolution and the fluid's gap of a spacing off dynamic walls chokes it.
# Materials: aluminium 2385 kg/m^3, c = 1180 J/kg/K, k = 90 W/m/K, latent heat 3.97e5
#   J/kg, solidus 913 K, liquidus 933 K, linear solid fraction, mushy viscosity factor
#   100, frozen above f_s = 0.9; die steel 7800 kg/m^3, c = 500, k = 30, its wall
#   particles standing for 10 mm of die behind the surface.
# Walls: the inlet sits in a chamber wider than the gate, more than a kernel support from
#   every wall (dynamic wall particles next to an inlet lose density without bound; see
#   docs/gallery/README.md).
# Size: spacing 1.5 mm; 2,034 die wall particles; 2,810 metal particles injected (none
#   lost).
# Expected runtime: about 45 s (42.5 s measured, 16,174 steps, 1 numba thread on a busy
#   2-core machine; numba compile excluded; the isothermal twin takes about as long).
# Production resolution: `sphcli run cases/hpdc_coaster_thermal_2d.yaml --set
#   particles.spacing=0.0005` (9x the particles, 3x the steps; about 20 minutes).
# Look at: solid_fraction and temperature at the end of filling (`sphcli postprocess
#   render runs/hpdc_coaster_thermal_2d --field solid_fraction --times 0.12`), the
#   velocity during the fill against the isothermal twin's; probes/melt.csv
#   (thermal_energy falls by heat_into_walls: 49 kJ per metre of depth by 0.12 s);
#   probes/top.csv (temperature and solid fraction at the top of the disc).
name: hpdc_coaster_thermal_2d
description: Aluminium at 10 K superheat die cast into a disc-shaped coaster cavity of a conducting die at 473 K
dimensions: 2

domain:
  min: [-0.06, -0.095]
  max: [0.06, 0.06]

particles:
  spacing: 0.0015
  smoothing_ratio: 1.3
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  aluminium:
    type: fluid
    density: 2385.0
    viscosity: 1.3e-3
    reference_velocity: 6.0    # c_s = 60 m/s: 5.3 m/s in the gate
    thermal: {conductivity: 90.0, specific_heat: 1180.0}
    phase_change:
      latent_heat: 3.97e5
      solidus: 913.0
      liquidus: 933.0
      mushy_viscosity_factor: 100.0
      rigid_above: 0.9

bodies:
  - name: die
    role: wall
    shape:
      type: union
      shapes:
        - {type: sphere, center: [0.0, 0.0], radius: 0.045}           # the coaster: a 90 mm disc
        - {type: box, min: [-0.006, -0.065], max: [0.006, -0.04]}     # gate, 12 mm wide
        - {type: box, min: [-0.015, -0.085], max: [0.015, -0.065]}    # chamber round the inlet
    fluid_side: inside
    thermal: {conductivity: 30.0, specific_heat: 500.0, density: 7800.0,
              initial_temperature: 473.0, depth: 0.01}

inlets:
  - name: shot               # in the chamber, 6 mm above its floor
    material: aluminium
    shape: {type: box, min: [-0.008, -0.079], max: [0.008, -0.079]}
    velocity: [0.0, 4.0]
    temperature: 943.0
    start: 0.0
    stop: 0.105

time:
  end: 0.12
  cfl: 0.25

output:
  directory: runs/hpdc_coaster_thermal_2d
  interval: 0.005
  fields: [velocity, pressure, temperature, solid_fraction, material]

probes:
  - {name: melt, type: totals, material: aluminium, interval: 0.001}
  - {name: front, type: extent, material: aluminium, axis: y, interval: 0.001}
  - {name: top, type: point, position: [0.0, 0.04], fields: [temperature, solid_fraction, velocity], interval: 0.001}

checkpoint:
  interval: 0.05
  keep: 2

numerics:
  artificial_viscosity: 0.05
