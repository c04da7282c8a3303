# Start-up Poiseuille flow between two no-slip plates, driven by a body force.
# Reproduces: Morris, Fox & Zhu, JCP 136 (1997) 214, fig. 2: gap L = 1e-3 m,
#   nu = 1e-6 m^2/s, rho = 1000 kg/m^3, F = 2e-4 m/s^2 (u_max = F L^2 / (8 nu) = 2.5e-5 m/s,
#   Re = 0.025); series solution in VALIDATION.md section 4 (tests/validation/analytic.py).
# Periodic in x (period 1e-3 m, three supports of the kernel below). Sound speed 100 u_max (Mach 0.01); the viscous limit
#   0.125 h^2 / nu sets dt anyway. No artificial viscosity, no density diffusion.
# Resolution: spacing 5e-5 (20 particles across the gap, default suite), 2.5e-5 (40,
#   validate.py).
# Kernel: the defaults, Wendland C2 at h = 1.5 dx, with the default viscous term (Morris
#   et al. 1997, numerics.viscous_term: morris). That term reads the lattice's second
#   moment of grad W, -sum y^2 F: 0.974 of its continuum value at h = 1.3 dx, 0.997 at
#   1.5 dx (tests/unit/test_fluid_terms.py), and the steady velocity scales with its
#   inverse. Measured, worst error / v_max at 20 across: 2.4 % at 1.3 dx (a miss),
#   0.21 % at 1.5 dx (0.19 % at 40). Cleary's central term (viscous_term: cleary) reads
#   the fourth moment instead, anisotropic on the lattice: sum x^2 y^2 F / r^2 is 0.81 of
#   its continuum value at 1.3 dx and 0.886 at 1.5 dx, and the flow runs 23 % and 12.7 %
#   too fast (0.6 % with the quintic spline at h = 2 dx, this file's kernel before).
# Expected runtime: about 5 s (20), about a minute (40), to t = 0.5 s.
# Look at: the point probes centre_* (y = L/2) and quarter_* (y = L/4), averaged over x.
name: poiseuille
description: Start-up Poiseuille flow (Morris et al. 1997)
dimensions: 2
domain:
  min: [0.0, -4.0e-4]
  max: [1.0e-3, 1.4e-3]
  periodic: [true, false]
particles:
  spacing: 5.0e-5
gravity: [2.0e-4, 0.0]        # the driving body force F
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3          # nu = 1e-6
    sound_speed: 2.5e-3
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
  - name: plates
    role: wall
    shape: {type: box, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
    open_faces: ["-x", "+x"]
    slip: no_slip
time:
  end: 0.5
  cfl: 0.25
output:
  interval: 0.05
probes:
  - {name: centre_1, type: point, position: [0.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_2, type: point, position: [1.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_3, type: point, position: [2.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_4, type: point, position: [3.5e-4, 5.0e-4], fields: [velocity]}
  - {name: centre_5, type: point, position: [4.5e-4, 5.0e-4], fields: [velocity]}
  - {name: quarter_1, type: point, position: [0.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_2, type: point, position: [1.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_3, type: point, position: [2.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_4, type: point, position: [3.5e-4, 2.5e-4], fields: [velocity]}
  - {name: quarter_5, type: point, position: [4.5e-4, 2.5e-4], fields: [velocity]}
numerics:
  artificial_viscosity: 0.0
  density_diffusion: 0.0
