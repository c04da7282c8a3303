# yaml-language-server: $schema=../schemas/case.schema.json
#
# Primary aluminium ingot casting (2D): molten aluminium at 943 K (10 K above its
# liquidus) pours from a fixed nozzle, 20 mm wide at 1 m/s, into a line of three open
# moulds (cavities 0.2 m x 0.08 m, 20 mm walls) that moves along under it at 0.4 m/s;
# each mould fills in 0.6 s. The pour stops at 1.5 s, the line slows to rest between
# 1.7 and 2.3 s, and the metal cools in the moulds to t = 12 s: a solid shell grows from
# the mould floor and walls (f_s > 0.9, frozen) while the bulk stays liquid.
# Reproduces: "Primary metal casting - Al ingot casting" in P. W. Cleary, "Large scale
#   industrial and geophysical flow modelling" (CSIRO;
#   /work/shared/seed/000_9ccd1cf82e0c20e0.txt): "A line of moulds passes under a
#   rotating wheel that distributes molten Al through nozzles and which is feed via a
#   launder from a furnace". Simplified: 2D, one fixed nozzle in place of the wheel and
#   launder, three moulds; the moulds are held at 473 K (a massive preheated mould)
#   rather than heating up; no air, no shrinkage, no surface oxide.
# Materials: aluminium 2385 kg/m^3, c = 1180 J/kg/K, k = 90 W/m/K, latent heat 3.97e5
#   J/kg, solidus 913 K, liquidus 933 K, linear solid fraction, mushy viscosity factor
#   100, frozen above f_s = 0.9.
# Mould thermal: held at 473 K. A conducting steel die (commented out below: k = 30,
#   c = 500, 7800 kg/m^3, 20 mm deep, from 473 K) works too but, in a first run to 4 s,
#   took half the heat the held mould does and no particle passed f_s = 0.32, so nothing
#   froze in a run of a few minutes. Even held, solidification is slow: the shell is
#   about two particles (10 mm) thick at 12 s, where the quasi-steady estimate
#   s = sqrt(2 k dT t / (rho L)) gives about 30 mm: heat crosses the gap of about a
#   spacing that the fluid keeps off dynamic wall particles. The whole ingot takes
#   minutes; run longer with `--end` to watch it.
# Frozen particles stop moving in space (physics/thermal.py), they are not carried with
#   a moving wall: had any frozen while the line was moving, the moulds would have moved
#   on without them. Here the first particles freeze after the line has stopped.
# Spill: 35 of 1,204 poured particles (3 %) are lost at 1.0-1.9 s: splashes off the
#   stream's impact thrown over the trailing lip of the last mould.
# Size: spacing 5 mm; 960 mould wall particles (moving); 1,204 metal particles poured,
#   1,169 in the moulds at the end.
# Expected runtime: about 3.5 minutes to t = 12 s (193 s measured, 149,731 steps, with 1
#   numba thread on a busy 2-core machine; numba compile excluded).
# Production resolution: `sphcli run cases/ingot_casting_2d.yaml --set
#   particles.spacing=0.0025` (4x the particles, 2x the steps; about 30 minutes); a
#   solid shell of a given thickness then takes the same time but is twice as many
#   particles thick.
# Look at: solid_fraction and temperature (`sphcli postprocess render
#   runs/ingot_casting_2d --field solid_fraction --times 12`): the frozen shell along
#   floor and walls; probes/totals.csv (thermal_energy falls by heat_into_walls, 8.1 MJ
#   per metre of depth by 12 s); probes/line.csv (the moulds' position and the force of
#   the metal on them).
name: ingot_casting_2d
description: Molten aluminium poured into a line of moving, conducting ingot moulds; it solidifies against them
dimensions: 2

domain:
  min: [-0.8, -0.05]
  max: [0.9, 0.3]

particles:
  spacing: 0.005
  smoothing_ratio: 1.3
  kernel: wendland_c2

gravity: [0.0, -9.81]

materials:
  aluminium:
    type: fluid
    density: 2385.0
    viscosity: 1.3e-3
    reference_velocity: 2.0    # c_s = 20 m/s: the stream lands at about 2 m/s
    thermal: {conductivity: 90.0, specific_heat: 1180.0}
    phase_change:
      latent_heat: 3.97e5
      solidus: 913.0
      liquidus: 933.0
      mushy_viscosity_factor: 100.0
      rigid_above: 0.9

bodies:
  - name: moulds             # three open moulds, 0.2 m x 0.08 m cavities, 20 mm steel walls
    role: wall
    shape:
      type: union
      shapes:
        - {type: polygon, points: [[-0.22, 0.0], [0.02, 0.0], [0.02, 0.1], [0.0, 0.1], [0.0, 0.02], [-0.2, 0.02], [-0.2, 0.1], [-0.22, 0.1]]}
        - {type: polygon, points: [[-0.46, 0.0], [-0.22, 0.0], [-0.22, 0.1], [-0.24, 0.1], [-0.24, 0.02], [-0.44, 0.02], [-0.44, 0.1], [-0.46, 0.1]]}
        - {type: polygon, points: [[-0.7, 0.0], [-0.46, 0.0], [-0.46, 0.1], [-0.48, 0.1], [-0.48, 0.02], [-0.68, 0.02], [-0.68, 0.1], [-0.7, 0.1]]}
    fluid_side: outside
    motion: {type: linear, velocity: ["0.4 * min(1, max(0, (2.3 - t) / 0.6))", 0.0], stop: 2.3}
    thermal: {temperature: 473.0}   # held at 473 K: a massive preheated mould
    # thermal: {conductivity: 30.0, specific_heat: 500.0, density: 7800.0,   # or a conducting
    #           initial_temperature: 473.0, depth: 0.02}                     # die (see header)

inlets:
  - name: nozzle             # fixed above the line, 0.1 m above the mould lips
    material: aluminium
    shape: {type: box, min: [-0.01, 0.2], max: [0.01, 0.2]}
    velocity: [0.0, -1.0]
    temperature: 943.0
    start: 0.0
    stop: 1.5

time:
  end: 12.0
  cfl: 0.25

output:
  directory: runs/ingot_casting_2d
  interval: 0.25
  fields: [velocity, temperature, solid_fraction, material]

probes:
  - {name: totals, type: totals, interval: 0.01}
  - {name: line, type: body, body: moulds, interval: 0.05}

checkpoint:
  interval: 4.0
  keep: 2
