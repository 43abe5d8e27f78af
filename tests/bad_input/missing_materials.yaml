# expect: 2 materials
dimension: 2
discretization:
  spacing: 0.001
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
time:
  steps: 10
