# 2D dam break (paper §4.1, Table 1; NOTES §4): a water column a = 0.145 m wide x 2a =
# 0.29 m high collapses in a rigid tank whose interior is 0.584 m long (Koshizuka & Oka's
# tank, not printed in the paper). Compared with Martin & Moyce (1952),
# martin_moyce_1952.csv: surge front Z = x_front / a against T = t sqrt(2 g / a).
#
# CI size (this file): dx = 7.25 mm (a / 20: 20 x 40 = 800 fluid points), c0 = 50 m/s
# (21 v_max, v_max = 2.38 m/s the paper's value; density variation ~ (v_max/c0)^2 ~ 0.2 %).
# c0 = 25 m/s (10 v_max) runs too but the surge's impact on the right wall (t ~ 0.29 s)
# compresses the fluid enough to bring up to 4 points within 0.5 dx of the wall points
# (counted as penetrations), and its front leads the data by dT = 0.14 instead of 0.03.
# The paper's size (check --full): dx = 5 mm (1682 fluid points), c0 = 1500 m/s.
# At present the full size fails (front far too slow, checkerboard pressure; docs/coupling.md).
# Lattice: cell-centred nodes from the origin, so the column box holds exactly 20 x 40
# points; the tank's right wall begins at the first node beyond x = 0.584 m (at 7.25 mm
# the first wall node is at 0.5909 m, the last fluid node column at 0.5836 m).
# Walls (left, right, bottom) 3 dx thick, rigid points; open top; walls 0.6 m high so
# the run-up on the right wall stays inside the tank up to t = 0.4 s.
# Time: dt fixed at 2e-5 s (0.72 of the fluid's stable step, see `perifrac check`) so that
# frames fall exactly on t = 0.1, 0.2, 0.3, 0.4 s (frame_every 5000); a series row every
# 1 ms (50 steps) for the front. End 0.4 s: T = 0.4 sqrt(2 g / a) = 4.65 (>= 3.2 needed by the data).
#
# Choices (NOTES §3, docs/coupling.md), each measured at this size (check --set ...):
# - wall_model adami (the paper's own wall force fails the hydrostatic tank, NOTES §3).
# - slip: free_slip: inviscid water (viscosity 0); the front of Martin & Moyce is not
#   governed by a wall boundary layer at this scale.
# - artificial viscosity acts on fluid-fluid bonds only (the code never applies it on
#   fluid-wall bonds, where it acts as wall friction, NOTES §3). C_l = 0.5 (the paper's
#   value in its sandstone case). It is a bulk viscosity that scales with c0: C_l = 2 (as
#   in the hydrostatic tank) slows the front (dZ/dT 29 % below the data at c0 = 50);
#   C_l = 0.5 at c0 = 100 m/s too (26 %), with a checkerboard pressure noise.
# - C_PST = 0 (the paper: 0.01 with v_max 2.38). Wall points are not in the shift sum, so
#   before points next to a wall were excluded from shifting (FluidSolidStep::advance), the
#   shift pushed them into the wall: the fluid crowded the left wall, splashed up it and
#   leaked into the bottom (56 penetrations, front dT = 0.27 ahead, at c0 = 25 m/s). With
#   that exclusion (c0 = 50 m/s),
#   C_PST 0.01 gives 0 penetrations, dZ/dT error 0.086, max |dZ| 0.114, dT 0.010, aligned
#   max |dZ| 0.106 (0.006 over the 0.10 tolerance); with C_PST 0 the aligned error is
#   0.089. Shifting is a numerical regulariser, not physics: off here.
# - surface_density_floor: true (docs/fluid.md): without it the truncated continuity sum
#   at the spreading free surface drives surface points to rho/rho0 = 0.5 by t = 0.04 s.
# - C_RF 0.01: the paper's value (Table 1); hydrostatic_initial: the column starts at rest
#   in hydrostatic equilibrium (the gate is removed at t = 0).
# - density_reinit_every: 0: the Shepard filter is off (it biases a free surface low).
# - The tank's right wall: its region ends at 0.58725 m (= 81 dx, halfway between the last
#   fluid column at 0.5836 m and the first wall node at 0.5909 m, i.e. where the lattice
#   puts the wall face), so that the rigid region, which the penetration count uses, has
#   no gap in front of the wall points. (Ending it at 0.584 counted 11 false penetrations:
#   points at 0.584-0.587 m, 0.6 dx from the wall points.) At dx = 5 mm the same region
#   puts the face at 0.585 m, and the walls are 4 layers thick (the 4th beyond the
#   horizon of every fluid point, so it never interacts).
dimension: 2
thickness: 1
discretization:
  spacing: 0.00725
materials:
  steel:
    density: 8000
    bulk_modulus: 160e9
    poisson_ratio: 0.3
bodies:
  - name: tank
    material: steel
    rigid: true
    region:
      difference:
        base: {box: {min: [-0.02175, -0.02175], max: [0.60575, 0.6]}}
        minus: [{box: {min: [0, 0], max: [0.58725, 0.7]}}]
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.145, 0.29]}}
    rho0: 998
    sound_speed: 50
    tait_exponent: 7
    hydrostatic_initial: true
    C_PST: 0
    v_max: 2.38
    C_l: 0.5
    C_RF: 0.01
    density_reinit_every: 0
    surface_density_floor: true
coupling:
  wall_model: adami
  slip: free_slip
gravity: [0, -9.8]
time:
  dt: 2e-5
  end_time: 0.4
output:
  frame_every: 5000
  series_every: 50
probes:
  # The surge front: largest x of a fluid point with >= 3 fluid neighbours within delta
  # (a splash or a lone point does not count). The check adds dx/2 (the edge of the
  # point's cell) to get the water's edge: Z = (x_front + dx/2) / a.
  - {name: front, field: fluid_front, axis: x}
  # Kernel-averaged pressure on the right wall near the bottom (impact of the surge).
  - {name: wall, field: pressure, point: [0.58, 0.016]}
