# 2D dam break (paper §4.1, Table 1; NOTES §4): a water column a = 0.145 m wide x 2a =
# 0.29 m high collapses in a rigid tank whose interior is 0.584 m long (Koshizuka & Oka's
# tank, not printed in the paper). Compared with Martin & Moyce (1952),
# martin_moyce_1952.csv: surge front Z = x_front / a against T = t sqrt(2 g / a).
#
# CI size (this file): dx = 7.25 mm (a / 20: 20 x 40 = 800 fluid points), c0 = 100 m/s
# (42 v_max, v_max = 2.38 m/s the paper's value; density variation ~ (v_max/c0)^2 ~ 0.06 %).
# c0 = 50 m/s passes the front metrics too (dZ/dT error 0.007) but the surge's impact on the
# right wall (t ~ 0.28 s) brings one point within 0.5 dx of the wall (a penetration).
# The paper's size (check --full): dx = 5 mm (1682 fluid points), c0 = 1500 m/s, C_l rescaled
# so that C_l c0 stays 10 m/s (below); it passes (docs/coupling.md).
# Lattice: cell-centred nodes from the origin, so the column box holds exactly 20 x 40
# points; the tank's right wall begins at the first node beyond x = 0.584 m (at 7.25 mm
# the first wall node is at 0.5909 m, the last fluid node column at 0.5836 m).
# Walls (left, right, bottom) 3 dx thick, rigid points; open top; walls 0.6 m high so
# the run-up on the right wall stays inside the tank up to t = 0.4 s.
# Time: dt fixed at 1e-5 s (0.72 of the fluid's stable step, see `perifrac check`) so that
# frames fall exactly on t = 0.1, 0.2, 0.3, 0.4 s (frame_every 10000); a series row every
# 1 ms (100 steps) for the front. End 0.4 s: T = 0.4 sqrt(2 g / a) = 4.65 (>= 3.2 needed by the data).
#
# Choices (NOTES §3, docs/coupling.md, docs/fluid.md), each measured (check --set ...):
# - wall_model adami (the paper's own wall force fails the hydrostatic tank, NOTES §3).
# - slip: free_slip: inviscid water (viscosity 0); the front of Martin & Moyce is not
#   governed by a wall boundary layer at this scale.
# - artificial viscosity acts on fluid-fluid bonds only (the code never applies it on
#   fluid-wall bonds, where it acts as wall friction, NOTES §3). Its linear term is a bulk
#   viscosity ~ C_l c0 delta, so C_l is set by C_l c0 = 10 m/s (C_l = 0.1 here, 0.00667 at
#   c0 = 1500): a fixed C_l made the front depend on the numerical sound speed (C_l = 0.5:
#   dZ/dT 8 % low at c0 = 50, 26 % at c0 = 100, 78 % at c0 = 1500). At c0 = 300 (dx 7.25 mm)
#   C_l c0 = 25 m/s runs 10 % slow, 10 m/s 7 %, 0 (no AV) 0.4 % but then the front leads by
#   dT = 0.24 and max |dZ| = 0.37 fails.
# - density_diffusion 0.1 (the delta-SPH value; docs/fluid.md): damps the pressure noise that
#   a large c0 makes of tiny density errors; at c0 = 300 it cut the aligned front error
#   from 0.17 to 0.11 (C_l c0 = 25 m/s).
# - C_PST = 0 (the paper: 0.01 with v_max 2.38). Points next to a wall are never shifted
#   (the fluid advance, app/step_plan.cpp); at c0 = 300 C_PST 0.01 changed dZ/dT error 0.070 -> 0.061
#   and the aligned error 0.093 -> 0.084. Shifting is a numerical regulariser: off here.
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
    sound_speed: 100
    tait_exponent: 7
    hydrostatic_initial: true
    C_PST: 0
    v_max: 2.38
    C_l: 0.1
    C_RF: 0.01
    density_reinit_every: 0
    surface_density_floor: true
    density_diffusion: 0.1
coupling:
  wall_model: adami
  slip: free_slip
gravity: [0, -9.8]
time:
  dt: 1e-5
  end_time: 0.4
output:
  frame_every: 10000
  series_every: 100
probes:
  # The surge front: largest x of a fluid point with >= 3 fluid neighbours within delta
  # (a splash or a lone point does not count). The check adds dx/2 (the edge of the
  # point's cell) to get the water's edge: Z = (x_front + dx/2) / a.
  - {name: front, field: fluid_front, axis: x}
  # Kernel-averaged pressure on the right wall near the bottom (impact of the surge).
  - {name: wall, field: pressure, point: [0.58, 0.016]}
