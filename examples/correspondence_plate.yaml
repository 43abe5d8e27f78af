# A notched plate pulled apart with the correspondence (non-ordinary state-based) model:
# 2D plane strain, 60 x 30 mm, a 6 mm edge notch, bottom edge fixed, top edge pulled up.
# The stress comes from a classical linear-elastic law of the non-local deformation
# gradient; `stabilization` is the zero-energy-mode control G_s (docs/models.md).
dimension: 2
thickness: 0.01
discretization:
  spacing: 0.001
  horizon: 3.0
materials:
  pmma:
    model: correspondence
    density: 1180
    youngs_modulus: 2.8e9
    poisson_ratio: 0.37
    influence: gaussian
    stabilization: 0.3      # 0.1 went unstable once the crack had crossed (step ~1050, the energy guard)
    fracture_toughness: 1.88e6
bodies:
  - name: plate
    material: pmma
    region: {box: {min: [0, 0], max: [0.06, 0.03]}}
precracks:
  - segment: [[0.0, 0.015], [0.006, 0.015]]
boundary_conditions:
  - name: bottom
    region: {box: {min: [0, 0], max: [0.06, 0.003]}}
    fixed: [x, y]
    no_fail: true            # grips do not break
  - name: top
    region: {box: {min: [0, 0.027], max: [0.06, 0.03]}}
    velocity: {x: 0, y: 1.0}
    no_fail: true
probes:
  - name: notch_tip
    point: [0.006, 0.015]
    field: damage
time:
  end_time: 5.0e-4
output:
  frame_every: 250
  series_every: 25
