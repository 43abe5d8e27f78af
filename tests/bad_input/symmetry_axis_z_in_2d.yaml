# expect: 16 symmetry_planes.0.axis
dimension: 2
discretization:
  spacing: 0.001
materials:
  steel:
    density: 7800
    youngs_modulus: 200e9
    poisson_ratio: 0.3
bodies:
  - name: plate
    material: steel
    region: {box: {min: [0, 0], max: [0.01, 0.01]}}
symmetry_planes:
  - position: 0.0
    axis: z
time:
  steps: 1
