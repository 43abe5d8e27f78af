# Fracture-energy validation, 2D plane strain (validation/fracture_energy/check).
#
# A 12 x 25 mm strip (dx = 1 mm, delta = 3 dx) is separated across the plane
# x = 6 mm, which lies between two lattice columns. The half x < 6 mm is held and
# the half x > 6 mm pulled along x at 0.1 m/s, both as a whole (every point of a
# half carries its support's velocity): then only the bonds crossing the plane
# stretch, and the work the supports do is exactly the energy that breaks them.
# (With elastic halves the crack surface also tears between the first and second
# columns of points, which adds 5-25 % and more: the lattice roughness of the
# crack, not the energy per area of the plane.) Points farther than delta from
# the plane are no_fail as well.
#
# Two precracks (notches) in the plane leave a 16 mm ligament, y in [4.1, 20.1] mm:
# deeper than a family (3.71 cells with partial volumes), so every bond across the
# ligament has both ends in the body and the ligament holds the bulk density of
# crossing bonds. Crack area = 16 mm x thickness.
#
# The check runs this case for LPS and PMB with every influence function
# (--set materials.solid.model=... etc.) and compares
#   G = (external_work_end - (kinetic_end - kinetic_0) - strain_end) / area
# with fracture_energy. The run ends at an opening of 0.06 mm (end_time x 0.1 m/s),
# 22 s_c dx for the largest s_c of the combinations; the last crossing bonds (nearly
# parallel to the plane) go at about 15 s_c dx. Per step the opening grows by
# 1 % of s_c dx, so bonds break at most that much above s_c.
dimension: 2
thickness: 0.001
discretization:
  spacing: 0.001
  horizon: 3.0
materials:
  solid:
    model: lps
    density: 2000
    youngs_modulus: 10e9
    poisson_ratio: 0.3333333333333333  # LPS away from 1/4, where its dilatation term vanishes
    influence: gaussian
    fracture_energy: 100
    fracture_calibration: none  # the paper's criterion: this check measures its energy
bodies:
  - name: bar
    material: solid
    region: {box: {min: [0, 0], max: [0.012, 0.025]}}
precracks:
  - segment: [[0.006, -0.001], [0.006, 0.0041]]
  - segment: [[0.006, 0.0201], [0.006, 0.026]]
boundary_conditions:
  - name: held
    region: {box: {min: [0, 0], max: [0.006, 0.025]}}
    fixed: [x, y]
  - name: pulled
    region: {box: {min: [0.006, 0], max: [0.012, 0.025]}}
    velocity: {x: 0.1, y: 0}
  - name: keep_left
    region: {box: {min: [0, 0], max: [0.003, 0.025]}}
    no_fail: true
  - name: keep_right
    region: {box: {min: [0.009, 0], max: [0.012, 0.025]}}
    no_fail: true
time:
  end_time: 6.0e-4
output:
  frame_every: 0
  series_every: 5
