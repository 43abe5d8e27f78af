# A 3D borehole pressurised by a reservoir (a small, sandstone-like cousin of
# validation/sandstone_injection, paper section 4.4): oil in a blind borehole of a
# sandstone cylinder, fed from the top by a pressure-controlled source
# (fluids.N.inflow.pressure: a reservoir whose pressure rises to 10 MPa over 0.25 ms behind
# the top of the oil column); the oil's pressure on the borehole wall splits the rock: the
# series show a breakdown curve (oil_inflow_pressure rises to ~6.5 MPa, cracks start, the
# pressure falls as the rock opens), the frames four radial cracks (along the cubic
# lattice's diagonals: at 3 spacings per borehole radius the lattice picks their direction).
# The paper's fluid method: the oil's
# points load the wall; they do not enter the cracks (fluid points need an opening of about
# a spacing, docs/coupling.md).
# Picture: /usr/bin/python3 tools/plot.py out/borehole_3d (a slice of the damage, the oil).
dimension: 3
discretization:
  spacing: 0.003
  horizon: 3
materials:
  sandstone:                 # the paper's sandstone (section 4.4): E ~ 7 GPa, G_c 22.9 J/m^2
    model: lps
    density: 2500
    bulk_modulus: 2.72e9
    shear_modulus: 3.24e9
    fracture_energy: 22.9
    fracture_calibration: lattice
regions:
  specimen: {cylinder: {center: [0, 0, 0], radius: 0.03, length_min: 0, length_max: 0.06}}
  borehole: {cylinder: {center: [0, 0, 0], radius: 0.0075, length_min: 0.024, length_max: 0.07}}
bodies:
  - name: rock
    material: sandstone
    region: {difference: {base: specimen, minus: [borehole]}}
boundary_conditions:
  - {name: bottom, body: rock, region: {box: {min: [-0.04, -0.04, -0.01], max: [0.04, 0.04, 0.003]}},
     fixed: [z]}
fluids:
  - name: oil
    region: {cylinder: {center: [0, 0, 0], radius: 0.0075, length_min: 0.024, length_max: 0.06}}
    rho0: 900
    sound_speed: 600          # numerical: rho0 c0^2 = 324 MPa, 27 x the source's pressure
    tait_exponent: 4
    viscosity: 5e-3
    C_l: 0.5
    C_q: 0.5
    density_reinit_every: 2
    # A reservoir behind the top 15 mm of the oil, its pressure ramped to 10 MPa: the piston
    # runs at (p_reservoir - p_oil) / (rho0 c0) and slows as the borehole comes up to it.
    inflow:
      region: {cylinder: {center: [0, 0, 0], radius: 0.0075, length_min: 0.045, length_max: 0.09}}
      velocity: [0, 0, -1]
      pressure: 10e6
      ramp_time: 2.5e-4
time:
  end_time: 6e-4
output:
  frame_every: 100
  series_every: 5
