# expect: 10 bodies.0
dimension: 3
discretization: {spacing: 0.0001}
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
bodies:
  - name: block
    material: rock
    region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
time:
  steps: 10
