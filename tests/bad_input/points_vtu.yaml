# expect: 5 bodies.0.points
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies: [{material: m, points: plate.vtu}]
time: {steps: 1}
