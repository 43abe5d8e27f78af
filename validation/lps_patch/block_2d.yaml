# LPS patch block, 2D plane strain: 20 x 20 cells of dx = 1 mm, delta = 3 dx.
# `check` overrides influence, poisson_ratio, lattice_angle and the gradient; the
# block is large enough that some points lie 2 delta + 2 dx from every face.
dimension: 2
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
    region: {box: {min: [0, 0], max: [0.02, 0.02]}}
    initial_displacement_gradient: [[1e-6, 0], [0, 0]]
    initial_displacement_origin: [0.01, 0.01]   # block centre: displacements stay tiny
time:
  steps: 0   # frame 0 only: forces at the pre-strained configuration
