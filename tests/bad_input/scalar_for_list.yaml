# expect: 10 bodies
dimension: 2
discretization:
  spacing: 0.001
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
bodies: plate
time:
  steps: 10
