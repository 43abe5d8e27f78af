# LPS patch block, 3D: 20 x 20 x 20 cells of dx = 1 mm, delta = 3 dx.
# `check` overrides influence, poisson_ratio and the gradient.
dimension: 3
discretization:
  spacing: 0.001
  horizon: 3
materials:
  m:
    model: lps
    density: 2000
    youngs_modulus: 10e9
    poisson_ratio: 0.2
    influence: gaussian
bodies:
  - name: block
    material: m
    region: {box: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
    initial_displacement_gradient: [[1e-6, 0, 0], [0, 0, 0], [0, 0, 0]]
    initial_displacement_origin: [0.01, 0.01, 0.01]
time:
  steps: 0
