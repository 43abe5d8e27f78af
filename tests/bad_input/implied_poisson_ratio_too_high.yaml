# expect: 9 materials.rock.shear_modulus
dimension: 2
discretization:
  spacing: 0.001
materials:
  rock:
    density: 2500
    youngs_modulus: 1e10
    shear_modulus: 3e9
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
time:
  steps: 10
