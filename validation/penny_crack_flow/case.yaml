# A penny-shaped crack pressurised through the crack flow, in 3D (issue 16: the crack flow in
# 3D; docs/coupling.md, "Crack flow"). Compared by `check` with Sneddon's penny in an
# infinite body, w(r) = (8 (1 - nu^2) p a / (pi E)) sqrt(1 - r^2/a^2).
#
# Quarter model: the crack (radius a = 1 m) lies in z = 0 centred on the origin; the planes
# x = 0 and y = 0 are symmetry planes (mirror layers, one horizon of images), both crack
# faces are real (the crack cells are the precrack's cut bonds between them). The block is
# x, y in [0, 3.5 a], z in [-3 a, 3 a], outer faces free.
# Spacing: dx = 0.125 m (a = 8 dx, 37,632 points, 4.3 M bonds) here; check --full runs 0.1
# and 0.0667 m. Horizon 3 dx; LPS with the paper's Gaussian influence; unbreakable (no
# fracture criterion), E 10 GPa, nu 0.2 (validation/sneddon_crack's rock).
# Load: the crack flow, its inlet cell (the one nearest the centre) held at p = 10 MPa
# (coupling.crack_inlet_pressure), the static solver solving the lubrication equation to its
# steady state at every iterate: a closed crack takes the inlet's pressure everywhere.
# The fluid: water (the crack flow takes its equation of state and viscosity); it has no
# points.
dimension: 3
discretization:
  spacing: 0.125
  horizon: 3
materials:
  rock:
    model: lps
    density: 2500
    youngs_modulus: 10e9
    poisson_ratio: 0.2
    influence: gaussian
bodies:
  - name: block
    material: rock
    region: {box: {min: [0, 0, -3], max: [3.5, 3.5, 3]}}
precracks:
  - disk: {center: [0, 0, 0], normal: [0, 0, 1], radius: 1.0}   # past x, y = 0: cuts the images' bonds too
symmetry_planes:
  - {axis: x, position: 0}
  - {axis: y, position: 0}
fluids:
  - {name: water, rho0: 1000, sound_speed: 1500, viscosity: 1e-3}
coupling:
  crack_flow: lubrication
  crack_inlet: [0.0625, 0.0625, 0]
  crack_inlet_pressure: 10e6
time:
  solver: static
  tolerance: 1e-6
  max_iterations: 50000
output:
  series_every: 50
