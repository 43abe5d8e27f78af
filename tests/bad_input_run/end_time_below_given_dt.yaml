# expect: 9 time.dt
dimension: 2
discretization: {spacing: 0.001}
materials: {m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}
bodies:
  - {name: square, material: m, region: {box: {min: [0, 0], max: [0.01, 0.01]}}}
time:
  end_time: 1e-7
  dt: 2e-7
