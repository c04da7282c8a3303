# Two-phase Neumann problem (VALIDATION.md 6c): water at T_i = 278.15 K (+5 C) freezes
#   against a wall held at T_w = 263.15 K (-10 C); melting point 273.15 K. Ice/water
#   properties of the worked example (k_s = 2.22, c_s = 2050, k_l = 0.56, c_l = 4217,
#   rho = 917 for both phases, L = 333.4 kJ/kg): lambda = 0.164165, front
#   s(t) = 2 lambda sqrt(alpha_s t). Both conductivities are scaled by 1e4, which scales
#   every diffusivity and so time by 1e-4 and leaves lambda unchanged (it depends only
#   on ratios): alpha_s = 1.18e-2 m^2/s.
# The phases' k and c are tables of T (tables/ice_water_k.csv, ice_water_c.csv): ice
#   below 273.05 K, water above 273.15 K, linear across the mushy range (solidus
#   273.05, liquidus 273.15 K: 1 % of T_m - T_w). With k(T) the conduction within the
#   material runs on the Kirchhoff potential int k dT (physics/thermal.py): the heat
#   released at the front crosses the ice with the ice's k, whereas the harmonic mean
#   of the particles' own k, the freezing particle's between ice's and water's, left
#   lambda 9.7 % short at dx = 0.01 (5.9 % at 0.005).
# Fluid at rest without gravity, periodic in y; the free end at x = 0.6 lies beyond 2
#   diffusion lengths of the water at the end time.
# Resolution: spacing 0.01 (default suite), 0.005 (validate.py); the front reaches
#   0.1 m (10 coarse spacings) at t = 7.86 s.
# Numerics: the defaults; the low sound speed lets the diffusion limit set the step.
# Expected runtime: about 5 s (0.01), one to two minutes (0.005).
# Look at: solid_fraction and temperature along x.
name: neumann
description: Two-phase Neumann problem, ice/water (freezing from a cold wall)
dimensions: 2
domain:
  min: [-0.05, 0.0]
  max: [0.65, 0.1]
  periodic: [false, true]
particles:
  spacing: 0.01
gravity: [0.0, 0.0]
materials:
  water:
    type: fluid
    density: 917.0
    viscosity: 0.0
    sound_speed: 0.1
    thermal: {conductivity: {file: tables/ice_water_k.csv}, specific_heat: {file: tables/ice_water_c.csv}}
    phase_change: {latent_heat: 333.4e3, solidus: 273.05, liquidus: 273.15}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.1]}
    initial: {temperature: 278.15}
  - name: cold_wall
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [0.6, 0.1]}
    open_faces: ["+x", "-y", "+y"]
    thermal: {temperature: 263.15}
time:
  end: 7.86
output:
  interval: 1.0
  fields: [temperature, solid_fraction]
probes:
  - {name: totals, type: totals}
