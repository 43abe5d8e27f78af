# Crack under pressure, coarse (from validation/sneddon_crack, paper §4.2): a crack of
# half-length l = 1 m in a 10 x 10 m quarter model (symmetry planes x = 0 and y = 0), its face
# loaded by 17.5 MPa, solved quasi-statically (adaptive dynamic relaxation). The aperture
# (apertures: crack, in the aperture output) compares with Sneddon's w(x) = 4 p l / E' sqrt(1 - x²/l²).
# Spacing 0.2 m (2,500 points; the validation case uses 0.1 m, the paper 0.025 m).
# Elastic: no fracture criterion, the bonds never break.
dimension: 2
thickness: 1
discretization:
  spacing: 0.2
  horizon: 3
materials:
  rock:
    model: lps
    density: 2500
    youngs_modulus: 10e9
    poisson_ratio: 0.2
    influence: gaussian
bodies:
  - name: plate
    material: rock
    region: {box: {min: [0, 0], max: [10, 10]}}
precracks:
  - segment: [[-1, 0], [1, 0]]     # past the mirror points of x = 0, to the tip at x = l
symmetry_planes:
  - axis: x
    position: 0
  - axis: y
    position: 0
boundary_conditions:
  - name: crack_face
    pressure: {value: 17.5e6, face: [[0, 0], [1, 0]], normal: [0, 1]}
apertures:
  - name: crack
    face: [[0, 0], [1, 0]]
    normal: [0, 1]
    symmetric: true
    samples: 19
time:
  solver: static
  tolerance: 1e-6
  max_iterations: 200000
output:
  series_every: 50
