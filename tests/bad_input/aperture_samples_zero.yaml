# expect: 18 apertures.0.samples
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
apertures:
  - name: crack
    face: [[0, 0], [1, 0]]
    normal: [0, 1]
    samples: 0
time:
  solver: static
