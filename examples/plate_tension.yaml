# A notched plate pulled apart: the default example. 2D plane strain LPS,
# 100 x 50 mm, a 10 mm edge notch, bottom edge fixed, top edge pulled up.
dimension: 2
thickness: 0.01
discretization:
  spacing: 0.001
  horizon: 3.0
materials:
  pmma:
    model: lps
    density: 1180
    youngs_modulus: 2.8e9
    poisson_ratio: 0.37
    influence: gaussian
    fracture_toughness: 1.88e6
bodies:
  - name: plate
    material: pmma
    region: {box: {min: [0, 0], max: [0.1, 0.05]}}
precracks:
  - segment: [[0.0, 0.025], [0.01, 0.025]]
boundary_conditions:
  - name: bottom
    region: {box: {min: [0, 0], max: [0.1, 0.003]}}
    fixed: [x, y]
    no_fail: true            # grips do not break
  - name: top
    region: {box: {min: [0, 0.047], max: [0.1, 0.05]}}
    velocity: {x: 0, y: 1.0}
    no_fail: true
probes:
  - name: notch_tip
    point: [0.01, 0.025]
    field: damage
time:
  end_time: 8.0e-4
output:
  frame_every: 250
  series_every: 25
