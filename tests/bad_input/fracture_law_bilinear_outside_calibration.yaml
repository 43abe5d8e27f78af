# expect: 10 materials.rock.fracture_energy
dimension: 3
discretization:
  spacing: 0.001
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
    fracture_energy: 22.9
    fracture_law: bilinear
    influence: constant   # 3D softening bonds are measured for the Gaussian influence only
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}
time:
  steps: 10
