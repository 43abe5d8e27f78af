# Hydrostatic tank (3D) at the settings docs/fluid.md and docs/coupling.md give a user: water
# at dx = 5 mm in a rigid tank of walls at 7.5 mm (1.5 x the fluid's spacing, seen through
# wall samples on the fluid's lattice, the default), Adami walls, no slip, c0 = 10 sqrt(2 g H),
# C_l = 2 (the tank's value: it damps the zero-energy mode of a fluid at rest) and the
# density diffusion at its usual value 0.1 (docs/fluid.md), 1 s. Without the diffusion the
# pressure of the top layers alternates from layer to layer (error 0.0208 at 1 s, misses
# 0.02; with it 0.0037): in 3D a column at rest needs it, in 2D it does not.
# Column 45 mm x 45 mm x H = 0.1 m (9 x 9 x 20 = 1620 points; 45 mm is 6 wall cells);
# walls 15 mm thick (the fluid's horizon).
dimension: 3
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
    spacing: 0.0075
    region:
      difference:
        base: {box: {min: [-0.015, -0.015, -0.015], max: [0.06, 0.06, 0.135]}}
        minus: [{box: {min: [0, 0, 0], max: [0.045, 0.045, 0.2]}}]
fluids:
  - name: water
    region: {box: {min: [0, 0, 0], max: [0.045, 0.045, 0.1]}}
    rho0: 1000
    sound_speed: 14
    tait_exponent: 7
    hydrostatic_initial: true
    C_l: 2
    C_RF: 0.01
    density_diffusion: 0.1
coupling:
  wall_model: adami
  slip: no_slip
gravity: [0, 0, -9.81]
time:
  end_time: 1.0
output:
  frame_every: 5000
  series_every: 500
