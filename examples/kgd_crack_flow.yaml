# KGD with the crack flow alone: a fluid-driven fracture with no fluid points.
#
# Water pumped into a 10 mm cut at the top of a confined PMMA block (200 x 150 mm, plane
# strain, 4 mm spacing: 1,900 points) opens it and drives a fracture down the block; the
# water follows the crack tip in the crack itself (coupling.crack_flow: lubrication: the
# cubic law on the cells of the broken bonds, docs/coupling.md), so the crack's pressure and
# opening are those of a real hydraulic fracture, not of fluid points that cannot enter an
# opening below one spacing. validation/kgd at twice its spacing (its crack-flow run, judged
# against the KGD toughness solution there); here a picture in well under a minute.
# Picture: /usr/bin/python3 tools/plot.py out/kgd_crack_flow (damage; the crack's water pressure).
dimension: 2
thickness: 1
discretization:
  spacing: 0.004
  horizon: 3
materials:
  pmma:
    model: lps
    density: 1180
    youngs_modulus: 2.8e9
    poisson_ratio: 0.37
    fracture_toughness: 1.88e6
    fracture_calibration: lattice   # s_c such that a crack grows at K_IC on this lattice
    fracture_law: bilinear          # softening bonds: the crack grows a row at a time (validation/kgd)
bodies:
  - name: block
    material: pmma
    region: {box: {min: [0, 0], max: [0.2, 0.15]}}
precracks:
  - segment: [[0.1, 0.14], [0.1, 0.2]]   # the 10 mm cut from the top face
boundary_conditions:
  - {name: top, region: {box: {min: [0, 0.146], max: [0.2, 0.15]}}, fixed: [y]}
  # 1 MPa confinement across the crack: body forces on 6 mm layers at the sides, ramped.
  - {name: confine_left, region: {box: {min: [0, 0], max: [0.008, 0.15]}},
     body_force: [1.25e8, 0], ramp_steps: 500}
  - {name: confine_right, region: {box: {min: [0.192, 0], max: [0.2, 0.15]}},
     body_force: [-1.25e8, 0], ramp_steps: 500}
fluids:
  - {name: water, rho0: 1000, sound_speed: 1500, viscosity: 1e-3}   # only in the crack
coupling:
  crack_flow: lubrication
  crack_inlet: [0.1, 0.15]            # the cell nearest this point takes the injection
  crack_injection_rate: 8e-4          # m^3/s (per metre of thickness), as validation/kgd
time:
  end_time: 0.03
output:
  frame_every: 3000
  series_every: 50
probes:
  - {name: crack, field: damage_front, point: [0.1, 0.15], direction: [0, -1], threshold: 0.4}
