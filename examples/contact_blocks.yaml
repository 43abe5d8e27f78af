# Contact between two bodies: a small block thrown down at 50 m/s onto a larger free block
# (2D plane strain LPS, as validation/contact_impact with a block instead of a disk). The
# bodies share no bonds; they touch through the short-range repulsive contact force
# (docs/case-file.md, contact). series.csv: contact_energy, contact_pairs, the momenta.
dimension: 2
thickness: 1
discretization:
  spacing: 0.001
  horizon: 3
materials:
  polymer:
    model: lps
    density: 1000
    youngs_modulus: 1e9
    poisson_ratio: 0.25
bodies:
  - name: base
    material: polymer
    region: {box: {min: [0, 0], max: [0.08, 0.025]}}
  - name: striker
    material: polymer
    region: {box: {min: [0.03, 0.028], max: [0.05, 0.038]}}
    initial_velocity: [0, -50]
contact:
  distance: 0.9      # x spacing (default)
  stiffness: 15      # x the omega = 1 PMB micromodulus (default)
  self_contact: false
  skin: 0.5          # x spacing (default)
time:
  end_time: 2.0e-4
output:
  frame_every: 200
  series_every: 2
