# Hydrostatic tank (2D): a water column at rest in a rigid tank.
#
# Column 0.1 m wide x H = 0.2 m high, dx = 5 mm (20 x 40 = 800 fluid points);
# tank walls (left, right, bottom) 3 dx thick of rigid points, open at the top.
# Sound speed c0 = 20 m/s ~ 10 sqrt(2 g H) = 19.8 m/s (weakly compressible:
# density variation ~ g H / c0^2 = 0.5 %). The fluid starts hydrostatic
# (p = rho0 g (H - y), density from the inverse Tait EoS) and must stay at rest.
# The tank is rigid (no bonds), so its material does not matter; the fluid sets the
# step, dt = 0.2 dx / c0 = 5e-5 s.
# End time 1 s (20 000 steps, ~100 acoustic transits of the column: long enough for
# a wall instability or a drift to show; --full runs 2 s). C_l = 2 (artificial
# viscosity, the omega-weighted form of docs/fluid.md) damps a zero-energy mode that
# otherwise grows from the start (C_l = 0: pressure error 0.17, 0.05 m/s at 1 s).
# wall_model: adami passes; paper fails (see docs/coupling.md).
dimension: 2
thickness: 1
discretization:
  spacing: 0.005
materials:
  tank_material:
    density: 1000
    youngs_modulus: 1e6
    poisson_ratio: 0.25
bodies:
  - name: tank
    material: tank_material
    rigid: true
    region:
      difference:
        base: {box: {min: [-0.015, -0.015], max: [0.115, 0.25]}}
        minus: [{box: {min: [0, 0], max: [0.1, 0.3]}}]
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.1, 0.2]}}
    rho0: 1000
    sound_speed: 20
    tait_exponent: 7
    hydrostatic_initial: true
    C_l: 2
    C_RF: 0.01
    density_reinit_every: 0
coupling:
  wall_model: adami
  slip: no_slip
gravity: [0, -9.81]
time:
  end_time: 1.0
output:
  frame_every: 2000
  series_every: 200
