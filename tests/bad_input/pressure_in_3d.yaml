# expect: 16 boundary_conditions.0.pressure
dimension: 3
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
    region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
boundary_conditions:
  - name: face
    pressure: {value: 1e6, face: [[0, 0], [1, 0]], normal: [0, 1]}
time:
  solver: static
