# Fluid benchmark: the 2D dam break of validation/dam_break_2d at the paper's size
# (dx = 5 mm: 29 x 58 = 1682 fluid points, c0 = 1500 m/s, C_l c0 = 10 m/s, dt = 5e-7 s),
# i.e. validation/dam_break_2d/case.yaml with the settings of its `check --full`.
# Small: it measures the per-step overhead of the coupled path more than bond throughput.
dimension: 2
thickness: 1
discretization:
  spacing: 0.005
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
    sound_speed: 1500
    tait_exponent: 7
    hydrostatic_initial: true
    C_PST: 0
    v_max: 2.38
    C_l: 0.006666666666666667
    C_RF: 0.01
    density_reinit_every: 0
    surface_density_floor: true
    density_diffusion: 0.1
coupling:
  wall_model: adami
  slip: free_slip
gravity: [0, -9.8]
time:
  dt: 5e-7
  steps: 2000
output:
  frame_every: 0
  series_every: 2000
