# Injection-induced fracture in sandstone (paper §4.4, Table 4; Fig. 16-18), at full size.
#
# A sandstone cylinder (radius 50 mm, 140 mm high, axis z) confined by 10.3 MPa vertically
# and 20.7 / 3.45 MPa horizontally (x / y), with a borehole from the top and a fixed steel
# tube in its upper part; oil pushed down the tube at 1 m/s pressurises the open borehole
# below the tube until the rock breaks (a fracture normal to y, the least stress, expected).
#
# Readings of the paper (docs/validation.md, "Sandstone"):
# - Geometry: the paper's tube has inner radius 5 mm and outer 9 mm "placed immediately
#   inside the borehole", whose diameter it gives as 6.35 mm (the experiment's 1/4 in). Both
#   cannot hold; the model's borehole is read as the tube's outer radius, 9 mm (an 18 mm
#   hole): it is the only reading in which the tube's 4 mm wall holds three 1.33 mm layers
#   and the oil inside it (radius 5 mm) ten 1 mm points across. Depths are not given: the
#   borehole here ends at mid-height (z = 70 mm), the tube 20 mm above it (z = 90 mm).
# - Sandstone: K 2.72 GPa and G 3.24 GPa as tabulated (they imply nu = 0.074, not the
#   table's 0.37); G_c 22.9 J/m^2 as given (it equals K_IC^2 / E with that E, a plane-stress
#   form) with the lattice calibration of s_c (crack growth at K_IC).
# - Oil: the EoS is Tait's with rho0 900, c0 3580 m/s, n 4 (its bulk modulus rho0 c0^2 is
#   11.5 GPa, not the tabulated 1.5 GPa: c0 is taken as given).
# - Confinement: the paper's body forces on three boundary layers, ramped over 400 steps:
#   laterally the traction sigma . n of the horizontal stress on the outer 3 rock layers
#   (cylinder_stress), vertically 10.3 MPa on the top 3 layers; bottom 3 layers fixed in z.
#   The injection runs from the first step (the paper starts it after the ramp: the piston
#   has moved 0.1 mm by then).
# - In situ (beyond the paper; check --paper leaves it out): no bond breaks during the ramp
#   and 600 steps after it, damped at 5e4 1/s (about the cylinder's lowest frequency, so its
#   waves settle), and the tensile (Poisson) stretch the confinement leaves in a bond is the
#   origin of its criterion afterwards (docs/models.md, "The in-situ state"). With the paper's
#   criterion the borehole wall breaks under the confinement alone, and without the damping
#   the ramp's waves break it right after the phase (KNOWN_FAILURE).
# Units SI.
dimension: 3
discretization:
  spacing: 0.0015
  horizon: 3
materials:
  sandstone:
    model: lps
    density: 2500
    bulk_modulus: 2.72e9
    shear_modulus: 3.24e9
    fracture_energy: 22.9
  steel:
    density: 7800
    bulk_modulus: 100e9
    shear_modulus: 74e9
regions:
  specimen: {cylinder: {center: [0, 0, 0], radius: 0.05, length_min: 0, length_max: 0.14}}
  borehole: {cylinder: {center: [0, 0, 0], radius: 0.009, length_min: 0.07, length_max: 0.2}}
bodies:
  - name: rock
    material: sandstone
    region: {difference: {base: specimen, minus: [borehole]}}
  - name: tube
    material: steel
    rigid: true
    spacing: 0.00133
    region: {tube: {center: [0, 0, 0], inner_radius: 0.005, outer_radius: 0.009,
                    length_min: 0.09, length_max: 0.14}}
fluids:
  - name: oil
    spacing: 0.001
    region:
      union:
        - {cylinder: {center: [0, 0, 0], radius: 0.005, length_min: 0.09, length_max: 0.14}}
        - {cylinder: {center: [0, 0, 0], radius: 0.009, length_min: 0.07, length_max: 0.09}}
    rho0: 900
    sound_speed: 3580
    tait_exponent: 4
    viscosity: 5e-3
    C_l: 0.5
    C_q: 0.5
    C_RF: 0.01
    density_reinit_every: 2
    # The oil above the tube's bottom moves down at 1 m/s; new rows enter at the top.
    inflow:
      region: {cylinder: {center: [0, 0, 0], radius: 0.005, length_min: 0.09, length_max: 0.2}}
      velocity: [0, 0, -1]
coupling:
  wall_model: adami
  slip: no_slip
contact:
  distance: 0.5      # x spacing: below the tube-rock gap at rest
boundary_conditions:
  - name: confinement_lateral
    body: rock
    region: {tube: {center: [0, 0, 0], inner_radius: 0.0455, outer_radius: 0.051,
                    length_min: 0, length_max: 0.14}}
    cylinder_stress: {xx: -20.7e6, yy: -3.45e6, center: [0, 0, 0], radius: 0.05, length: 0.14}
    ramp_steps: 400
  - name: confinement_top
    body: rock
    region: {box: {min: [-0.06, -0.06, 0.1355], max: [0.06, 0.06, 0.15]}}
    body_force: [0, 0, -2.2889e9]   # -10.3 MPa / 4.5 mm (three layers)
    ramp_steps: 400
  - name: bottom
    body: rock
    region: {box: {min: [-0.06, -0.06, -0.01], max: [0.06, 0.06, 0.0045]}}
    fixed: [z]
damping: 0.01
in_situ: {steps: 1000, damping: 5.0e4}
probes:
  # Kernel-averaged oil pressure in the open borehole below the tube (paper Fig. 18).
  - {name: below_tube, field: pressure, point: [0, 0, 0.08]}
time:
  dt: 2.5e-7
  steps: 8000
output:
  frame_every: 2000
  series_every: 20
