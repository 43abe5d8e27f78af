# expect: 16 coupling.crack_feed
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
  - {name: water, rho0: 1000, sound_speed: 1500, viscosity: 1e-3}
coupling: {crack_flow: lubrication, crack_inlet: [0.05, 0.1], crack_inlet_pressure: 1e6, crack_feed: points}
time:
  steps: 10
