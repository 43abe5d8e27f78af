# expect: 14 bodies.1.spacing
dimension: 2
discretization: {spacing: 0.01}
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
    critical_stretch: 0.001
bodies:
  - name: left
    material: rock
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
  - name: right
    material: rock
    region: {box: {min: [0.1, 0], max: [0.2, 0.1]}}
    spacing: 0.005
fluids:
  - {name: water, rho0: 1000, sound_speed: 10, viscosity: 1e-3}
coupling:
  crack_flow: lubrication
  crack_inlet: [0.05, 0.05]
  crack_injection_rate: 1e-6
time:
  steps: 10
