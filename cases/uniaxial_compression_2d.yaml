# yaml-language-server: $schema=../schemas/case.schema.json
#
# Uniaxial compression of a brittle specimen (2D, plane strain): a basalt block 50 mm
# wide and 100 mm tall between two rigid platens closing at 1 m/s each (nominal strain
# rate 20 /s), with platen friction 0.5, to 1 % nominal strain.
# Reproduces: "Fracture in uniaxial compression" in P. W. Cleary, "Large scale
#   industrial and geophysical flow modelling" (CSIRO; seed): "Uniaxial compression
#   generates lateral tension. Early damage occurs near the loading pistons due to initial
#   high stresses. Damage propagates vertically from both ends and gradually weakens the
#   specimen. Vertical fault lines appear. Free edges aid in inhibit tensile stress growth
#   so surface layers are not damaged, resulting in fracture parallel to but inside the
#   edges."
# Material: basalt (rho 2900, K 58.3 GPa, G 26.9 GPa, as the seed's Koyna base) with Benz
#   & Asphaug's (1994) Weibull flaws, k = 5e34 m^-3, m = 8.5: the weakest flaw (V = 5e-3
#   m^3) opens at eps_min = 1.5e-4, 15 MPa of tension. The same set-up at dx = 2 mm
#   is validation 4 of issue 14 (tests/validation/damage/compression.yaml).
# Speed: a lab test runs at 1e-5 /s; the elastic step (dt = 5.7e-8 s) makes 20 /s the
#   slowest affordable rate, still quasi-static (the platens move at 2e-4 of c_l).
# Runtime: 5,000 particles, 8,800 steps to 0.5 ms: about a minute on 2 cores.
# Look at: damage at 0.1, 0.15 and 0.25 ms (gallery). Measured: the first damage at
#   70-75 microseconds, in short vertical cracks standing on both platens; by 0.15 ms
#   they run vertically from both ends into the block, inside the free edges, which
#   stay intact; by 0.25 ms the vertical faults have joined and most of the block is
#   damaged, apart from columns of intact rock between the faults.
name: uniaxial_compression_2d
description: Basalt block in uniaxial compression between closing platens, Grady-Kipp damage
dimensions: 2

domain:
  min: [-0.03, -0.02]
  max: [0.08, 0.12]

particles:
  spacing: 0.001
  smoothing_ratio: 1.3         # as its gallery pictures were made (the default was 1.3)

gravity: [0.0, 0.0]

materials:
  basalt:
    type: solid
    density: 2900.0
    bulk_modulus: 5.83e10
    shear_modulus: 2.69e10
    damage: {weibull_k: 5.0e34, weibull_m: 8.5, seed: 3}

bodies:
  - name: specimen
    role: solid
    material: basalt
    shape: {type: box, min: [0.0, 0.0], max: [0.05, 0.1]}
    friction: 0.5
  - name: bottom_platen
    role: wall
    shape: {type: box, min: [-0.02, -0.008], max: [0.07, 0.0]}
    fluid_side: outside
    motion: {type: linear, velocity: [0.0, 1.0]}
  - name: top_platen
    role: wall
    shape: {type: box, min: [-0.02, 0.1], max: [0.07, 0.108]}
    fluid_side: outside
    motion: {type: linear, velocity: [0.0, -1.0]}

time:
  end: 5.0e-4
  cfl: 0.25

output:
  directory: runs/uniaxial_compression_2d
  interval: 2.5e-5
  fields: [velocity, stress, von_mises, damage, active_flaws]

probes:
  - {name: energy, type: totals, interval: 5.0e-6}
  - {name: width, type: extent, material: basalt, axis: x, interval: 5.0e-6}

checkpoint:
  interval: 2.5e-4
  keep: 2
