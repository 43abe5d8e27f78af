# Crack under pressure (paper §4.2, Table 2; NOTES §4), loaded directly on the crack face
# (no fluid), solved quasi-statically. Compared with Sneddon's aperture of a crack of
# half-length l in an infinite plane strain body, w(x) = (4 p l / E') sqrt(1 - (x/l)^2),
# E' = E / (1 - nu^2), by `check` (aperture_crack.csv, 9 points x = 0.1 l ... 0.9 l).
#
# Quarter model: the body is x in [0, 10], y in [0, 10] m (the paper's size; 10 l from the
# crack to the outer edges, which are free: the finite body opens the crack about 1.1 %
# more than one twice its size, measured with a 20 m x 20 m quarter at dx = 0.2 m). The crack lies
# on y = 0 from x = 0 to l = 1 m.
# Spacing: dx = 0.1 m here (CI size, 10,000 points); check --full sets 0.025 m (the paper's,
# 160,000 points), --convergence also 0.2 and 0.05. Horizon 3 dx, as in the paper.
#
# Symmetry (the paper's fictitious boundary layers, one horizon of mirror points):
# - x = 0: the crack's centre line, a symmetry plane over its whole length.
# - y = 0: the crack plane. It is mirrored over its *whole* length and the precrack below
#   cuts every real-image bond that crosses the crack; beyond the tip the images hold the
#   plane (u_y = 0 there by symmetry, no `fixed` condition needed: the cell-centred lattice
#   has no point on the plane, and the images move opposite to their sources). Restricting
#   the y plane to x >= l instead would drop the bonds that pass around the tip (from a point
#   above the crack to the image of another point above it, crossing y = 0 beyond x = l):
#   that made the tip 3-6 % too compliant against the whole plate (docs/case-file.md).
#   `check` runs the whole plate too (symmetry_max_rel_diff).
# Precrack: y = 0 from x = -1 (past the mirror points of x = 0, whose reach is below 0.4 m
# at dx = 0.1 m; at dx = 0.2 m it is 0.74 m) to the tip at x = l.
#   The tip lies on a cell face, so bonds pass exactly through it (to the images across
#   y = 0): they are kept at half weight (docs/models.md, "Precracks").
#
# Load: the crack-face pressure as a face pressure on the layer of points next to the face
# (docs/models.md, "Face pressure"): 17.5 MPa here; check sets 17.5 and 8.7 MPa (Table 2).
# Material: Table 2's rock, E 10 GPa, nu 0.2, rho 2500 (rho does not enter a static solve),
# LPS plane strain with the paper's Gaussian influence (alpha 0.4, the default). No fracture
# criterion: the bonds never break, as the benchmark is elastic.
# Solver: adaptive dynamic relaxation to a residual of 1e-6 (tightened to 1e-8 the l1
# aperture error changed by 3e-6). About 1,700 iterations at dx = 0.1 m.
# Output: the aperture at 99 samples (x = 0.01 ... 0.99 m; the metric points are among
# them); frames only at the first and last iterate.
dimension: 2
thickness: 1
discretization:
  spacing: 0.1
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
  - segment: [[-1, 0], [1, 0]]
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
    samples: 99
time:
  solver: static
  tolerance: 1e-6
  max_iterations: 200000
output:
  series_every: 100
