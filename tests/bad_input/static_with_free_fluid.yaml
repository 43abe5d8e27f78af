# expect: 15 time.solver
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: plate, material: m, region: {box: {min: [0, 0], max: [0.1, 0.1]}}}
fluids:
  - name: water
    region: {box: {min: [0, -0.05], max: [0.1, 0]}}
    rho0: 1000
    sound_speed: 20
time:
  tolerance: 1e-6
  max_iterations: 100
  solver: static
