# expect: 14 fluids.0.region
dimension: 2
discretization: {spacing: 0.01}
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
bodies:
  - name: block
    material: rock
    region: {box: {min: [0, 0], max: [0.2, 0.1]}}
fluids:
  - name: water
    region: {box: {min: [0.15, 0.05], max: [0.3, 0.2]}}
    rho0: 1000
    sound_speed: 10
time:
  steps: 10
