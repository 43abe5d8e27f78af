# expect: zero_volume.csv 4 bodies.0.points
dimension: 2
thickness: 0.01
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies: [{material: m, points: zero_volume.csv}]
time: {steps: 1}
