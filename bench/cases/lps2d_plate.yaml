# 2D plane-strain LPS plate, 400 x 400 points, Gaussian influence, delta = 3 dx,
# partial volumes (the default families: ~37 bonds a point), initial velocity field.
dimension: 2
thickness: 0.001
discretization:
  spacing: 0.001
  horizon: 3.0
materials:
  rock:
    model: lps
    density: 2500
    youngs_modulus: 10e9
    poisson_ratio: 0.2
    influence: gaussian
    fracture_energy: 50
    fracture_calibration: none  # kept as the earlier benchmark figures were measured
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [0.4, 0.4]}}
    initial_velocity: [0.01, 0]
time:
  steps: 200
output:
  frame_every: 0
  series_every: 200
