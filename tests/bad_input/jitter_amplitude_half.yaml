# expect: 6 bodies.0.jitter.amplitude
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {material: m, region: {box: {min: [0, 0], max: [1, 1]}}, jitter: {amplitude: 0.5, seed: 1}}
time: {steps: 1}
