# A 2D bubble column: a sparger 1 cm above the floor of a 0.2 m wide tank filled to
# 0.4 m, bearing 200 bubbles/s of 2 mm (Tomiyama, clean water) for 0.5 s, with
# coalescence and breakup above We = 3. The bubbles' keys only: it validates
# (tests/validation/bubbles/test_bubble_rise.py); the case that runs such a column is
# cases/bubble_column_2d.yaml (bubble_setup.py puts the bubbles on the module seam).
name: bubble_column
dimensions: 2
domain: {min: [0.0, 0.0], max: [0.2, 0.5]}
particles: {spacing: 0.005}
gravity: [0.0, -9.81]
materials:
  water: {type: fluid, density: 998.2, viscosity: 1.002e-3, sound_speed: 20.0}
bodies:
  - name: water
    role: fluid
    material: water
    shape: {type: box, min: [0.0, 0.0], max: [0.2, 0.4]}
time: {end: 1.0}
output: {interval: 0.05}
bubbles:
  gas: {density: 1.2, surface_tension: 0.0728}
  drag: tomiyama_pure
  emitters:
    - {name: sparger, region: {type: box, min: [0.09, 0.01], max: [0.11, 0.02]},
       rate: 200.0, diameter: 2.0e-3, start: 0.0, stop: 0.5}
  coalescence: true
  breakup_weber: 3.0
