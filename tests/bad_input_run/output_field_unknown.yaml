# expect: 11 output.fields
dimension: 2
discretization: {spacing: 0.001}
materials: {m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}
bodies:
  - {name: square, material: m, region: {box: {min: [0, 0], max: [0.01, 0.01]}}}
time: {steps: 1}
output:
  fields:
    - damage
    - no_such_field
