# Sweep: the dam break's surge front against viscosity over three decades (the seed's
# "effect of Reynolds number"). The base is cases/dam_break_2d.yaml at a coarse spacing
# (0.008 m, about 400 fluid particles) run to t = 0.25 s; the water viscosity goes from
# 1e-3 Pa s (water) to 1.0 Pa s (a thick oil), i.e. the Reynolds number
# Re = rho sqrt(g a) a / mu from about 1e5 down to about 1e2 (a = 0.114 m).
# Shows: the front arrival time at x = 0.3 m and the front position at t = 0.2 s. At
#   the low viscosities the front follows Martin & Moyce (arrival near t = 0.15 s); the
#   most viscous column lags behind.
# Run: sphcli sweep cases/viscosity_sweep.yaml --workers 2
#      sphcli postprocess sweep runs/viscosity_sweep --x materials.water.viscosity --y arrival_x0_3
# Expected runtime: WALL_1 with 1 worker, WALL_2 with 2 workers on a 2-core machine
#   (numba compile excluded, cached after the first run).
# Look at: runs/viscosity_sweep/summary.csv (one row per viscosity), the PNG of the
#   postprocess command, and any variant on its own (runs/viscosity_sweep/v003 is an
#   ordinary run directory: sphcli postprocess render runs/viscosity_sweep/v003).
base: dam_break_2d.yaml
mode: grid
parameters:
  materials.water.viscosity: [1.0e-3, 1.0e-2, 1.0e-1, 1.0]
  particles.spacing: [0.008]
  time.end: [0.25]
output: runs/viscosity_sweep
metrics:
  - {name: arrival_x0_3, probe: front, column: max, first_above: 0.3}
  - {name: front_at_0_2, probe: front, column: max, at: 0.2}
