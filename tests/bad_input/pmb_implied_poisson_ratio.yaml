# expect: 10 materials.rock.bulk_modulus
dimension: 2
discretization:
  spacing: 0.001
materials:
  rock:
    model: pmb
    density: 2500
    youngs_modulus: 1e10
    bulk_modulus: 5.5555555556e9
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
time:
  steps: 10
