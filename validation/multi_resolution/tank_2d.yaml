# Hydrostatic tank (2D) for walls at another spacing than the fluid (issue 18).
#
# validation/hydrostatic_tank's column (water, dx = 5 mm, H = 0.2 m, c0 = 20 m/s, C_l = 2,
# Adami walls, 1 s), 0.09 m wide instead of 0.1 m so that the walls' cells end on the inner
# faces for every wall spacing the check sets (10, 7.5, 5 and 3.33 mm: 0.09 m is 9, 12, 18
# and 27 of them). The walls are 20 mm thick: at least the fluid's horizon (15 mm) for all.
# The check sets bodies.0.spacing (and the walls' outer box, a whole number of cells).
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
        base: {box: {min: [-0.02, -0.02], max: [0.11, 0.25]}}
        minus: [{box: {min: [0, 0], max: [0.09, 0.3]}}]
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.09, 0.2]}}
    rho0: 1000
    sound_speed: 20
    tait_exponent: 7
    hydrostatic_initial: true
    C_l: 2
    C_RF: 0.01
coupling:
  wall_model: adami
  slip: no_slip
gravity: [0, -9.81]
time:
  end_time: 1.0
output:
  frame_every: 5000
  series_every: 500
