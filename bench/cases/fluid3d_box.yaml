# Fluid benchmark: a water column sloshing in an open-topped rigid box (an offset column
# released at rest, i.e. a 3D dam break inside a closed box). 5 mm spacing, delta = 3 dx
# (122 fluid neighbours in the interior), Gaussian influence.
# Fluid: 50 x 40 x 50 = 100 000 points, x in [0, 0.25], y in [0, 0.2], z in [0, 0.25] m.
# Box interior 0.4 x 0.2 x 0.3 m; walls 3 dx thick (= delta, so a fluid point next to a
# wall has a full family), rigid.
# The fluid settings are those of the dam breaks (validation/dam_break_*): adami walls,
# free slip, AV on fluid bonds, density diffusion 0.1, surface density floor, no shifting,
# no Shepard filter. c0 = 25 m/s (about 10 sqrt(2 g H)); dt fixed below the fluid's
# stable step (`perifrac check`).
dimension: 3
discretization:
  spacing: 0.005
materials:
  steel:
    density: 8000
    bulk_modulus: 160e9
    poisson_ratio: 0.3
bodies:
  - name: box
    material: steel
    rigid: true
    region:
      difference:
        base: {box: {min: [-0.015, -0.015, -0.015], max: [0.415, 0.215, 0.3]}}
        minus: [{box: {min: [0, 0, 0], max: [0.4, 0.2, 0.35]}}]
fluids:
  - name: water
    region: {box: {min: [0, 0, 0], max: [0.25, 0.2, 0.25]}}
    rho0: 998
    sound_speed: 25
    tait_exponent: 7
    hydrostatic_initial: true
    C_PST: 0
    v_max: 2.2
    C_l: 0.4
    C_RF: 0.1
    density_reinit_every: 0
    density_diffusion: 0.1
    surface_density_floor: true
coupling:
  wall_model: adami
  slip: free_slip
gravity: [0, 0, -9.8]
time:
  dt: 3.5e-5
  steps: 50
output:
  frame_every: 0
  series_every: 50
