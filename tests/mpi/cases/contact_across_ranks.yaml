# Two blocks thrown at each other along x (2D, plane strain): equal halves of the points,
# so Zoltan's first cut falls in the gap between them and every contact pair joins points
# of two ranks (tests/CMakeLists.txt, mpi_identity_contact_across_ranks). The blocks meet
# after ~8 us, press for ~40 us and part again; no supports, no damping.
dimension: 2
thickness: 1
discretization:
  spacing: 0.001
  horizon: 3
materials:
  polymer: {model: lps, density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}
bodies:
  - {name: left, material: polymer, region: {box: {min: [0, 0], max: [0.02, 0.012]}},
     initial_velocity: [50, 0]}
  - {name: right, material: polymer, region: {box: {min: [0.0212, 0.0022], max: [0.0412, 0.0142]}},
     initial_velocity: [-50, 0]}
contact: {distance: 0.9, stiffness: 15, skin: 0.5}
time:
  end_time: 6.0e-5
output:
  frame_every: 50
  series_every: 2
