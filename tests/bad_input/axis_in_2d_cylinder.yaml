# expect: 13 bodies.0.region.cylinder.axis
dimension: 2
discretization:
  spacing: 0.001
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
bodies:
  - name: plate
    material: rock
    region: {cylinder: {center: [0, 0], radius: 1, axis: [0, 1]}}
time:
  steps: 10
