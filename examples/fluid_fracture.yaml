# The default example (scripts/quickstart.sh): a fluid-driven fracture fed from a well.
#
# A confined PMMA block (200 x 150 mm, plane strain, 4 mm spacing: 1,880 points) with a
# water-filled well 8 mm wide and 34 mm deep from its top face and a 10 mm notch below it.
# Water is pumped into the well (fluids.water.inflow: a volume-rate source of 1.6e-3 m^3/s
# per metre); its pressure opens the notch, and the crack that runs down the block takes the
# water from the well's points (coupling.crack_feed: points) and carries it to its tip in
# the crack itself (coupling.crack_flow: lubrication, the cubic law on the broken bonds'
# cells; docs/coupling.md), where fluid points could not follow an opening far below one
# spacing. Series: water_inflow_pressure (the well), crack_reach and crack_fluid_reach (the
# crack and its water), crack_injected_volume (what the well gave the crack).
# Picture: /usr/bin/python3 tools/plot.py out/fluid_fracture (damage, the water's pressure).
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
regions:
  well: {box: {min: [0.0955, 0.116], max: [0.1045, 0.2]}}
bodies:
  - name: block
    material: pmma
    region: {difference: {base: {box: {min: [0, 0], max: [0.2, 0.15]}}, minus: [well]}}
precracks:
  - segment: [[0.1, 0.117], [0.1, 0.106]]   # the notch below the well
boundary_conditions:
  - {name: top, region: {box: {min: [0, 0.146], max: [0.2, 0.15]}}, fixed: [y]}
  # 1 MPa confinement across the crack: body forces on 8 mm layers at the sides, ramped.
  - {name: confine_left, region: {box: {min: [0, 0], max: [0.008, 0.15]}},
     body_force: [1.25e8, 0], ramp_steps: 500}
  - {name: confine_right, region: {box: {min: [0.192, 0], max: [0.2, 0.15]}},
     body_force: [-1.25e8, 0], ramp_steps: 500}
fluids:
  - name: water
    region: {box: {min: [0.0955, 0.116], max: [0.1045, 0.15]}}   # the well: 2 x 9 points
    rho0: 1000
    sound_speed: 600     # numerical (water: 1500): a fluid step as long as the solid's
    viscosity: 1e-3
    C_l: 0.5
    C_q: 0.5
    density_reinit_every: 2
    inflow:               # the pump: the well's top 4 rows pushed down at rate / 8 mm
      region: {box: {min: [0.0955, 0.132], max: [0.1045, 0.2]}}
      velocity: [0, -1]
      rate: 1.6e-3
coupling:
  crack_flow: lubrication
  crack_feed: points      # the well's points feed the crack cells they touch
  crack_inlet: [0.1, 0.116]   # where crack_reach is measured from: the well's bottom
time:
  end_time: 0.03
output:
  frame_every: 3000
  series_every: 50
