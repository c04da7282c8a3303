# Piston wave flume: regular waves from a piston paddle, absorbed by a damping zone.
# Reproduces: issue 15 validations 1 and 2 (VALIDATION.md section 9): h = 0.5 m,
#   T = 1.5 s, target H = 0.1 m; linear theory k = 2.22298 1/m, L = 2.8265 m,
#   kh = 1.1115, c_g = 1.4011 m/s, Biesel piston H/S = 1.08205, so S = 0.0924 m.
# Flume: water 0 <= x <= 10.9 m (3.86 L); paddle at x = 0 (a wall box behind the water,
#   moving along +x); gauges g0, g1, g2 at 2, 2.25 and 2.5 L; a damping zone from
#   7.5 m to the end wall at 10.9 m (1.2 L, quadratic ramp, beta = 10 1/s).
# Measured over the last 3 periods (the run ends when the reflection of the end wall has
#   come back to g0: ramp + (2 x 10.9 - 5.65) / c_g = 14.5 s, plus the window):
#   the incident height and the reflection coefficient (Goda & Suzuki 1976, pairs g0-g1
#   and g1-g2, L/4 apart), the wavelength from the phase difference of g0 and g2 (L/2
#   apart, where a reflected wave shifts both phases alike).
# Scheme: the defaults, the material's sound_speed 20 m/s (9 sqrt(g h)) and
#   particles.smoothing_ratio 2.0: at the default 1.5 the wavelength is within the 3 %
#   (piston +1.9 % at 0.05 m, +0.9 % at 0.025 m; flap +2.3 % at 0.04 m, +1.7 % at
#   0.02 m), but the numerical dissipation is larger: the incident height reads
#   -17.7 % and -9.8 % (piston), -28.3 % and -15.5 % (flap), against -12.6 %, -6.7 %,
#   -18.3 % and -9.2 % at 2.0 (session 15; standing_tank.yaml's wave decays about
#   twice as fast at 1.5 as at 2.0). At 1.3, the default before issue 11, the waves
#   ran 6.5-10 % long at both resolutions (piston L = 3.01 m at 0.05 m, 3.06 m at
#   0.025 m; flap 1.615 m at 0.04 m, 1.619 m at 0.02 m), an error of the kernel width
#   that did not fall with the spacing (cases/wave_flume_2d.yaml: the sloshing check).
#   Artificial viscosity off (numerics.artificial_viscosity 0): the default alpha = 0.01
#   acts as a viscosity nu = alpha h c / (2 (d + 2)) = 2.5e-3 m^2/s here, which damps a
#   wave as exp(-2 nu k^2 t) (less, as it acts on approaching pairs only), up to a tenth
#   of its height by the gauges. With it the piston's incident height read -18.6 % at
#   0.05 m and -13.8 % at 0.025 m, without it -14.1 % and -7.2 %; the flap's -34.9 % at
#   0.04 m and -16.7 % at 0.02 m, without it -24.6 % and -9.4 %. Density diffusion keeps
#   the flow smooth without it (with both off the wave is lost in noise).
# Resolution: spacing 0.05 m (10 particles in the depth, H = 2 dx) in the default suite;
#   0.025 m in scripts/validate.py (tests/validation/wave_bench.py).
name: piston_flume
description: Regular waves from a piston paddle, absorbed by a damping zone
dimensions: 2
domain:
  min: [-0.5, -0.2]
  max: [11.1, 1.0]
particles:
  spacing: 0.05
  smoothing_ratio: 2.0
  kernel: wendland_c2
gravity: [0.0, -9.81]
materials:
  water:
    type: fluid
    density: 1000.0
    viscosity: 1.0e-3
    sound_speed: 20.0
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [10.9, 0.5]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.4, 0.0], max: [10.9, 0.8]}
    open_faces: ["+y"]
  - name: paddle
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [0.0, 0.8]}
    fluid_side: outside
    motion: {type: wave_paddle, kind: piston, height: 0.1, period: 1.5, depth: 0.5}
damping_zones:
  - name: beach
    region: {type: box, min: [7.5, -0.1], max: [10.9, 1.0]}
    direction: [1.0, 0.0]
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 19.0
output:
  interval: 1.0
probes:
  - {name: g0, type: gauge, position: [5.6530]}
  - {name: g1, type: gauge, position: [6.3596]}
  - {name: g2, type: gauge, position: [7.0663]}
