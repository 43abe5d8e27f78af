# KGD hydraulic fracture, toughness-dominated (paper §4.3, Table 3; NOTES §4). CI size.
# A 200 x 150 mm PMMA block (E 2.8 GPa, nu 0.37, rho 1180, K_IC 1.88 MPa m^0.5: the reader
# derives the critical stretch from K_IC) with a notch 10 mm deep x 4 mm wide at the top
# middle. Water is pushed down a tube (two rigid strips 3 dx thick on the top face, 12 dx
# high) by an inflow boundary at 0.2 m/s (4 mm x 0.2 m/s = 0.0008 m^3/s per metre): the
# buffer is the top 4 rows (>= the horizon); new rows are created at the inlet, so the
# injection lasts the run (docs/coupling.md, "Inflow"). Nothing is put on the crack faces:
# the fluid loads the solid through the coupling only.
# Confinement: 1 MPa compression in x as body-force layers 3 dx thick on the left and
# right faces (b = 1 MPa / 3 dx), ramped over 1 ms. Top face (one layer) fixed in y.
# precrack: x = 0.1 from just below the notch up through the tube, so that no bond spans
# the notch (at dx = 2 mm, delta = 6 mm > the 4 mm notch width).
# CI size (this file): dx = 2 mm (7490 solid points), 0.03 s at dt = 1e-6 s (30,000 steps,
# about 3 minutes on one core). check --full: dx = 1 mm, dt = 5e-7 s, 0.1 s (the paper's),
# generated from this file by check's with_spacing(), which also checks that this file is
# what it generates at dx = 2 mm.
# Fluid: c0 = 1500 m/s (the paper's): dt = 1e-6 s is CFL 0.75 at dx = 2 mm (the estimate
# uses 0.2; the run is stable at 0.75, as the paper's 5e-7 s at 1 mm is). C_l set by
# C_l c0 = 10 m/s as in the dam breaks; density_diffusion 0.1 and surface_density_floor
# keep a c0 = 1500 fluid stable (validation/dam_break_2d). C_PST 0.01, v_max 0.2, C_RF 0.01
# (Table 3). No viscosity (toughness-dominated regime); free slip.
# Probes: injection pressure at the top of the notch; crack length = furthest point with
# damage >= 0.4 below the top (damage_front); the fluid front (lowest fluid point with 2
# fluid neighbours within delta).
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
    fracture_calibration: none  # the paper's criterion, as measured so far (docs/validation.md)
bodies:
  - name: specimen
    material: pmma
    region:
      difference:
        base: {box: {min: [0, 0], max: [0.2, 0.15]}}
        minus: [{box: {min: [0.098, 0.14], max: [0.102, 0.16]}}]
  - name: tube_left
    material: pmma
    rigid: true
    region: {box: {min: [0.092, 0.15], max: [0.098, 0.174]}}
  - name: tube_right
    material: pmma
    rigid: true
    region: {box: {min: [0.102, 0.15], max: [0.108, 0.174]}}
precracks:
  - segment: [[0.1, 0.139], [0.1, 0.2]]
boundary_conditions:
  - {name: top, body: specimen, region: {box: {min: [0, 0.148], max: [0.2, 0.15]}}, fixed: [y]}
  - {name: confine_left, body: specimen, region: {box: {min: [0, 0], max: [0.006, 0.15]}},
     body_force: [1.6666666666666666e8, 0], ramp_steps: 1000}
  - {name: confine_right, body: specimen, region: {box: {min: [0.194, 0], max: [0.2, 0.15]}},
     body_force: [-1.6666666666666666e8, 0], ramp_steps: 1000}
fluids:
  - name: water
    region: {box: {min: [0.098, 0.14], max: [0.102, 0.174]}}
    rho0: 1000
    sound_speed: 1500
    tait_exponent: 7
    C_PST: 0.01
    v_max: 0.2
    C_l: 0.006666666666666667
    C_RF: 0.01
    surface_density_floor: true
    density_diffusion: 0.1
    inflow: {region: {box: {min: [0.098, 0.166], max: [0.102, 0.18]}}, velocity: [0, -0.2]}
coupling:
  wall_model: adami
  slip: free_slip
time:
  dt: 1e-6
  end_time: 0.03
output:
  frame_every: 5000
  series_every: 50
probes:
  - {name: injection, field: pressure, point: [0.1, 0.15]}
  - {name: crack, field: damage_front, point: [0.1, 0.15], direction: [0, -1], threshold: 0.4}
  - {name: fluid, field: fluid_front, axis: -y, min_neighbours: 2}
