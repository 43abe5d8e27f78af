# expect: 20 coupling.wall_sampling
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
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
fluids:
  - name: water
    region: {box: {min: [0, 0.1], max: [0.1, 0.2]}}
    rho0: 1000
    sound_speed: 10
coupling:
  wall_sampling: fluid
time:
  steps: 10
