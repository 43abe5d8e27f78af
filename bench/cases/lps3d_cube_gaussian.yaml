# The LAMMPS reference cube with the paper's Gaussian influence (alpha = 0.4).
# 41^3 simple-cubic points, spacing 1 mm, horizon 3.0001 mm (122 bonds inside),
# K = G = 14.9 GPa, rho = 2200, omega = 1/r, no partial volumes (as LAMMPS), dt = 1e-8 s.
dimension: 3
discretization:
  spacing: 0.001
  horizon: 3.0001
  lattice_origin: [-0.0005, -0.0005, -0.0005]
  partial_volumes: false
materials:
  cube:
    model: lps
    density: 2200
    bulk_modulus: 14.9e9
    shear_modulus: 14.9e9
    influence: gaussian
    critical_stretch: 0.0005
bodies:
  - name: cube
    material: cube
    region: {box: {min: [-0.0005, -0.0005, -0.0005], max: [0.0405, 0.0405, 0.0405]}}
    initial_velocity: [0.001, 0, 0]
time:
  steps: 100
  dt: 1.0e-8
output:
  frame_every: 0
  series_every: 100
