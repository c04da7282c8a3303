# Sweep: the dam break's surge front against viscosity over three decades (the seed's
# "effect of Reynolds number"). The base is cases/dam_break_2d.yaml at a coarse spacing
# (0.008 m, about 400 fluid particles) run to t = 0.25 s; the water viscosity goes from
# 1e-3 Pa s (water) to 1.0 Pa s (a thick oil), i.e. the Reynolds number
# Re = rho sqrt(g a) a / mu from about 1e5 down to about 1e2 (a = 0.114 m).
# Shows: the front arrival time at x = 0.3 m (arrival_x0_3) and the front position at
#   t = 0.2 s (front_at_0_2). Up to 0.1 Pa s (Re >= 1e3) the collapse is inertial and
#   viscosity hardly moves the front (arrival about 0.165 s at this spacing); at 1 Pa s
#   (Re about 1e2) it arrives about 3 % later and is about 4 % behind at t = 0.2 s
#   (measured with the default Morris viscous term: 0.1643 to 0.1697 s, 0.370 to 0.356 m).
# Run: sphcli sweep cases/viscosity_sweep.yaml --workers 2
#      sphcli postprocess sweep runs/viscosity_sweep --x materials.water.viscosity --y arrival_x0_3
# Expected runtime (2-core machine shared with other jobs, numba kernels already cached):
#   about 9 s with --workers 1 and 8 s with --workers 2 (each variant about 2 s of time
#   loop, 2545 steps of 900 particles); add about a minute the first time, when numba
#   compiles the kernels.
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
