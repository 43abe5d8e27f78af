# expect: 13 coupling.mirror_walls
dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: tank, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0.13, 0]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
    rho0: 1000
    sound_speed: 20
coupling:
  mirror_walls: sometimes
time: {steps: 1}
