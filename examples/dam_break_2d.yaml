# 2D dam break, coarse (from validation/dam_break_2d, paper §4.1): a water column
# a = 0.145 m wide x 2a high collapses in a rigid tank 0.58 m long and surges along its floor.
# Semi-Lagrangian peridynamic fluid (weakly compressible, Tait EoS) against rigid walls.
# Spacing a / 10 (10 x 20 = 200 fluid points; the validation case uses a / 20, the paper a / 29).
# The fluid settings are the validation case's (why each: validation/dam_break_2d/case.yaml):
# c0 = 100 m/s (about 40 x the fastest water, 2.4 m/s), C_l c0 = 10 m/s, density_diffusion 0.1,
# surface_density_floor, no shifting, Adami walls with free slip.
# Lattice: cell-centred nodes from the origin; the tank's inner right face lies on the cell
# face x = 40 dx = 0.58 m, the walls are 3 dx thick.
dimension: 2
thickness: 1
discretization:
  spacing: 0.0145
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
        base: {box: {min: [-0.0435, -0.0435], max: [0.6235, 0.6]}}
        minus: [{box: {min: [0, 0], max: [0.58, 0.7]}}]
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
  dt: 2e-5
  end_time: 0.4
output:
  frame_every: 5000
  series_every: 100
probes:
  - {name: front, field: fluid_front, axis: x}
  - {name: wall, field: pressure, point: [0.575, 0.03]}
