# Flap wave flume: regular waves from a flap hinged at the bed, absorbed by a damping zone.
# Reproduces: issue 15 validation 1, the flap at another kh (VALIDATION.md section 9):
#   h = 0.4 m, T = 1.0 s, target H = 0.05 m; linear theory k = 4.29257 1/m,
#   L = 1.4637 m, kh = 1.7170, c_g = 0.8942 m/s, Biesel flap H/S = 0.91304, so the
#   stroke at the still-water surface S = 0.0548 m.
# Flume: water 0 <= x <= 5.76 m (3.9 L); the flap a wall box behind the water, hinged
#   at the bed at x = 0; gauges g0, g1, g2 at 2, 2.25 and 2.5 L; a damping zone from
#   4.0 m to the end wall at 5.76 m (1.2 L, quadratic ramp, beta = 10 1/s).
# Measured over the last 3 periods, after the end wall's reflection is back at g0
#   (ramp + (2 x 5.76 - 2.93) / c_g = 11.6 s, plus the window): the incident height
#   (Goda & Suzuki, pairs g0-g1 and g1-g2) and the wavelength (phases of g0 and g2).
# Scheme: the defaults, the material's sound_speed 20 m/s (10 sqrt(g h)) and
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
#   acts as a viscosity nu = alpha h c / (2 (d + 2)) = 2.0e-3 m^2/s here, which damps a
#   wave as exp(-2 nu k^2 t) (less, as it acts on approaching pairs only), up to a tenth
#   of its height by the gauges. With it the piston's incident height read -18.6 % at
#   0.05 m and -13.8 % at 0.025 m, without it -14.1 % and -7.2 %; the flap's -34.9 % at
#   0.04 m and -16.7 % at 0.02 m, without it -24.6 % and -9.4 %. Density diffusion keeps
#   the flow smooth without it (with both off the wave is lost in noise).
# Resolution: spacing 0.04 m (10 particles in the depth) in the default suite; 0.02 m
#   in scripts/validate.py (tests/validation/wave_bench.py).
name: flap_flume
description: Regular waves from a bottom-hinged flap, absorbed by a damping zone
dimensions: 2
domain:
  min: [-0.5, -0.2]
  max: [6.0, 0.8]
particles:
  spacing: 0.04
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
    shape: {type: box, min: [0.0, 0.0], max: [5.76, 0.4]}
    initial: {hydrostatic: true}
  - name: flume
    role: wall
    shape: {type: box, min: [-0.4, 0.0], max: [5.76, 0.7]}
    open_faces: ["+y"]
  - name: flap
    role: wall
    shape: {type: box, min: [-0.3, 0.0], max: [0.0, 0.7]}
    fluid_side: outside
    motion:
      type: wave_paddle
      kind: flap
      height: 0.05
      period: 1.0
      depth: 0.4
      hinge: [0.0, 0.0]
damping_zones:
  - name: beach
    region: {type: box, min: [4.0, -0.1], max: [5.76, 0.8]}
    direction: [1.0, 0.0]
numerics:
  artificial_viscosity: 0.0    # see the header
time:
  end: 14.6
output:
  interval: 1.0
probes:
  - {name: g0, type: gauge, position: [2.9274]}
  - {name: g1, type: gauge, position: [3.2933]}
  - {name: g2, type: gauge, position: [3.6593]}
