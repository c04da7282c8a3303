# yaml-language-server: $schema=../../../schemas/case.schema.json
# Uniaxial compression of a brittle specimen between moving platens (issue 14,
# validation 4; the seed's "Fracture in uniaxial compression"): a 2D basalt block 0.05 m
# wide and 0.1 m tall (K 58.3 GPa, G 26.9 GPa, rho 2900: the Koyna dam's base in the
# seed; Benz & Asphaug (1994) Weibull k = 5e34 m^-3, m = 8.5, VALIDATION.md 8) between
# two wall platens closing at 1 m/s each (nominal strain rate 20 /s) with friction 0.5.
# The weakest flaw opens at eps_min = (1 / (k V))^(1/m) = 1.5e-4 (V = 5e-3 m^3), a
# tensile stress of 15 MPa; the platens' friction confines the block's ends, and
# compression makes lateral tension. Look at: where damage starts (near the platens), its
# symmetry about the mid-plane, the free edges (less damaged than the interior, seed).
# Runtime: dt = cfl h / c_l = 1.1e-7 s at dx = 2 mm (c_l = 5700 m/s), 1,250 particles,
# 2,300 steps to 2.5e-4 s (0.5 % strain): seconds; dx = 1 mm in scripts/validate.py.
name: compression
description: brittle specimen in uniaxial compression between moving platens
dimensions: 2
domain: {min: [-0.05, -0.02], max: [0.1, 0.12]}
particles: {spacing: 0.002}
gravity: [0.0, 0.0]
materials:
  basalt:
    type: solid
    density: 2900.0
    bulk_modulus: 5.83e10
    shear_modulus: 2.69e10
    damage: {weibull_k: 5.0e34, weibull_m: 8.5, seed: 1}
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
time: {end: 2.5e-4, cfl: 0.25}
output:
  interval: 2.5e-5
  fields: [velocity, stress, von_mises, damage, active_flaws]
probes:
  - {name: energy, type: totals, interval: 5.0e-6}
