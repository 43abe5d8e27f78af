# expect: 12 materials.rock.fracture_law
dimension: 2
discretization:
  spacing: 0.001
materials:
  rock:
    model: correspondence
    density: 2500
    youngs_modulus: 1e10
    poisson_ratio: 0.2
    fracture_energy: 22.9
    fracture_law: bilinear
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
time:
  steps: 10
