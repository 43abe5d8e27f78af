# expect: 13 bodies.0.region.annulus
dimension: 3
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
    region: {annulus: {center: [0, 0, 0], inner_radius: 1, outer_radius: 2}}
time:
  steps: 10
