# Fracture-energy validation, 3D (validation/fracture_energy/check).
#
# A 12 x 17 x 17 mm block (dx = 1 mm, delta = 3 dx) is separated across the plane
# x = 6 mm, which lies between two lattice layers. The half x < 6 mm is held and
# the half x > 6 mm pulled along x at 0.25 m/s, both as a whole (every point of a
# half carries its support's velocity): then only the bonds crossing the plane
# stretch, and the work the supports do is exactly the energy that breaks them.
# (With elastic halves the crack surface also tears between the first and second
# layers of points, which adds 5-25 % and more: the lattice roughness of the
# crack, not the energy per area of the plane.) Points farther than delta from
# the plane are no_fail as well.
#
# Four precracks (notches) in the plane leave an 8 x 8 mm ligament, y and z in
# [4.1, 12.1] mm: deeper than a family (3.87 cells with partial volumes), so every
# bond across the ligament has both ends in the body and the ligament holds the
# bulk density of crossing bonds. Crack area = 64 mm^2.
#
# The check runs this case for LPS and PMB with every influence function and
# compares G = (external_work_end - (kinetic_end - kinetic_0) - strain_end) / area
# with fracture_energy. The run ends at an opening of 0.06 mm (end_time x 0.25 m/s),
# 22 s_c dx or more for every combination; the last crossing bonds go at about
# 15 s_c dx. Per step the opening grows by 3 % of s_c dx.
dimension: 3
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
  - name: block
    material: solid
    region: {box: {min: [0, 0, 0], max: [0.012, 0.017, 0.017]}}
precracks:
  - rectangle: {corner: [0.006, -0.001, -0.001], edge1: [0, 0.019, 0], edge2: [0, 0, 0.0051]}
  - rectangle: {corner: [0.006, -0.001, 0.0121], edge1: [0, 0.019, 0], edge2: [0, 0, 0.0059]}
  - rectangle: {corner: [0.006, -0.001, -0.001], edge1: [0, 0.0051, 0], edge2: [0, 0, 0.019]}
  - rectangle: {corner: [0.006, 0.0121, -0.001], edge1: [0, 0.0059, 0], edge2: [0, 0, 0.019]}
boundary_conditions:
  - name: held
    region: {box: {min: [0, 0, 0], max: [0.006, 0.017, 0.017]}}
    fixed: [x, y, z]
  - name: pulled
    region: {box: {min: [0.006, 0, 0], max: [0.012, 0.017, 0.017]}}
    velocity: {x: 0.25, y: 0, z: 0}
  - name: keep_left
    region: {box: {min: [0, 0, 0], max: [0.003, 0.017, 0.017]}}
    no_fail: true
  - name: keep_right
    region: {box: {min: [0.009, 0, 0], max: [0.012, 0.017, 0.017]}}
    no_fail: true
time:
  end_time: 2.4e-4
output:
  frame_every: 0
  series_every: 5
