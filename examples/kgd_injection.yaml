# A small KGD-like injection (from validation/kgd, paper §4.3, at half the block's size):
# water pushed down a tube into a notch at the top of a 100 x 75 mm PMMA block confined by
# 1 MPa in x. The fluid loads the solid through the coupling only (nothing on the crack
# faces). Spacing 2 mm (about 1,900 solid points), 6 ms: the notch fills (about 12 MPa at
# its mouth) and damage up to 0.4 reaches 16 mm below the top face, 6 mm below the notch. Run longer and this half-size block splits through by about
# 9 ms (the confinement and the top's hold are the full-size case's, not scaled with it).
# dt = 1e-6 s is above the estimate (`check` says so): CFL 0.75 of the c0 = 1500 fluid,
# stable as in validation/kgd. The lattice calibration of s_c is on (the default;
# validation/kgd uses the paper's s_c, fracture_calibration: none).
# What it shows: the injection, the pressure building in the notch (probe `injection`), the
# confinement and the damage at the notch. It is not a validated KGD: the fluid does not
# follow a crack narrower than the spacing (validation/kgd/KNOWN_FAILURE); the crack flow
# that will carry it is being added.
# Fluid settings as in validation/kgd (why each: its case.yaml): c0 = 1500 m/s with
# C_l c0 = 10 m/s, density_diffusion 0.1, surface_density_floor, C_PST 0.01, v_max 0.2
# (the inflow's speed), Adami walls, free slip. Inflow: the top 4 rows of the tube (>= the
# horizon) are the buffer; new rows enter at the inlet, so the injection lasts the run.
dimension: 2
thickness: 1
discretization:
  spacing: 0.002
  horizon: 3
materials:
  pmma:
    model: lps
    density: 1180
    youngs_modulus: 2.8e9
    poisson_ratio: 0.37
    fracture_toughness: 1.88e6
bodies:
  - name: specimen
    material: pmma
    region:
      difference:
        base: {box: {min: [0, 0], max: [0.1, 0.075]}}
        minus: [{box: {min: [0.048, 0.065], max: [0.052, 0.085]}}]
  - name: tube_left
    material: pmma
    rigid: true
    region: {box: {min: [0.042, 0.075], max: [0.048, 0.099]}}
  - name: tube_right
    material: pmma
    rigid: true
    region: {box: {min: [0.052, 0.075], max: [0.058, 0.099]}}
precracks:
  - segment: [[0.05, 0.064], [0.05, 0.125]]   # from below the notch up through the tube
boundary_conditions:
  - {name: top, body: specimen, region: {box: {min: [0, 0.073], max: [0.1, 0.075]}}, fixed: [y]}
  - {name: confine_left, body: specimen, region: {box: {min: [0, 0], max: [0.006, 0.075]}},
     body_force: [1.6666666666666666e8, 0], ramp_steps: 1000}    # 1 MPa / (3 dx)
  - {name: confine_right, body: specimen, region: {box: {min: [0.094, 0], max: [0.1, 0.075]}},
     body_force: [-1.6666666666666666e8, 0], ramp_steps: 1000}
fluids:
  - name: water
    region: {box: {min: [0.048, 0.065], max: [0.052, 0.099]}}
    rho0: 1000
    sound_speed: 1500
    tait_exponent: 7
    C_PST: 0.01
    v_max: 0.2
    C_l: 0.006666666666666667
    C_RF: 0.01
    surface_density_floor: true
    density_diffusion: 0.1
    inflow: {region: {box: {min: [0.048, 0.091], max: [0.052, 0.105]}}, velocity: [0, -0.2]}
coupling:
  wall_model: adami
  slip: free_slip
time:
  dt: 1e-6
  end_time: 0.006
output:
  frame_every: 1000
  series_every: 50
probes:
  - {name: injection, field: pressure, point: [0.05, 0.075]}
  - {name: crack, field: damage_front, point: [0.05, 0.075], direction: [0, -1], threshold: 0.4}
  - {name: fluid, field: fluid_front, axis: -y, min_neighbours: 2}
