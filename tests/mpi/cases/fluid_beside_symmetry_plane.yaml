# A dynamic fluid of points beside a symmetry plane (issue 21): a water column (x in
# [-0.0435, 0.145] m: it reaches one horizon across the plane x = 0, over the floor's
# images) collapses onto an elastic floor (soft, so that it moves under the water) whose
# bottom layer is held. The floor's mirror images across x = 0 are walls of the water next
# to the plane; they accelerate as their roots, reflected (coupling/wall_coupling.cpp),
# which every rank reads from the whole solid's view. 0.05 s of flow; the fluid settings
# are examples/dam_break_2d.yaml's.
dimension: 2
thickness: 1
discretization:
  spacing: 0.0145
materials:
  soft:
    density: 2000
    bulk_modulus: 2e7
    poisson_ratio: 0.3
bodies:
  - name: floor
    material: soft
    region: {box: {min: [0, -0.0435], max: [0.29, 0]}}
symmetry_planes:
  - {axis: x, position: 0}
boundary_conditions:
  - {name: base, body: floor, region: {box: {min: [0, -0.0435], max: [0.29, -0.029]}}, fixed: [x, y]}
fluids:
  - name: water
    region: {box: {min: [-0.0435, 0], max: [0.145, 0.29]}}
    rho0: 998
    sound_speed: 100
    tait_exponent: 7
    hydrostatic_initial: true
    C_PST: 0
    v_max: 2.38
    C_l: 0.1
    C_RF: 0.01
    density_reinit_every: 0
    surface_density_floor: true
    density_diffusion: 0.1
coupling:
  wall_model: adami
  slip: free_slip
gravity: [0, -9.8]
time:
  end_time: 0.05
output:
  frame_every: 500
  series_every: 50
