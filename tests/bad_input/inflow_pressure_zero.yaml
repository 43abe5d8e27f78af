# expect: 16 fluids.0.inflow.pressure
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: tube, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0.13, 0]}}}
time: {steps: 1}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
    rho0: 998
    sound_speed: 20
    inflow:
      region: {box: {min: [0, 0.06], max: [0.1, 0.1]}}
      velocity: [0, -1]
      pressure: 0
