# expect: 18 regions.b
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
    region: a
time:
  steps: 10
regions:
  a: {union: [b]}
  b: a
