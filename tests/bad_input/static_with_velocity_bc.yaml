# expect: 16 boundary_conditions.0.velocity
dimension: 2
discretization:
  spacing: 0.1
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [1, 1]}}
boundary_conditions:
  - region: {box: {min: [0, 0], max: [0.1, 1]}}
    velocity: {x: 0.01}
time:
  solver: static
