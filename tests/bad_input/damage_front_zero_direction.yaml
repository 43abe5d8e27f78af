# expect: 10 probes.0.direction
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: plate, material: m, region: {box: {min: [0, 0], max: [0.1, 0.1]}}}
time: {steps: 1}
probes:
  - {name: crack, field: damage_front, point: [0.05, 0.1],
     direction: [0, 0]}
