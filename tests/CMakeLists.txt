find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test folder; every *.cpp in it is part of that executable.
foreach(kind unit verification)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  if(sources)
    add_executable(${kind}_tests ${sources})
    target_link_libraries(${kind}_tests PRIVATE perifrac_lib GTest::gtest GTest::gtest_main)
    # -Wno-restrict: GCC 12 false positive in std::string concatenation (GCC bug 105329).
    target_compile_options(${kind}_tests PRIVATE ${PERIFRAC_WARNINGS} -Wno-restrict)
    target_compile_definitions(${kind}_tests PRIVATE
      PERIFRAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PERIFRAC_BINARY="$<TARGET_FILE:perifrac>")
    add_dependencies(${kind}_tests perifrac)
    # One thread per test: ctest runs tests side by side on a 2-core machine, and
    # oversubscribed OpenMP threads spin-wait each other to a crawl.
    gtest_discover_tests(${kind}_tests PROPERTIES LABELS ${kind} ENVIRONMENT OMP_NUM_THREADS=1
                         DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Python-level checks of the command's output (VTK reads the VTU).
add_test(NAME vtu_opens_in_vtk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/check_vtu.py
                 $<TARGET_FILE:perifrac> ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/vtu_check)
set_tests_properties(vtu_opens_in_vtk PROPERTIES LABELS output ENVIRONMENT OMP_NUM_THREADS=1)

# The lattice calibration end to end (validation/crack_onset/measure_ratio.py): one calibrated
# strip of the table's rig must grow within 5 % of K_IC (about 10 s).
add_test(NAME crack_onset_strip_calibrated
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/validation/crack_onset/measure_ratio.py --self-test
                 --perifrac $<TARGET_FILE:perifrac> --out ${CMAKE_CURRENT_BINARY_DIR}/crack_onset_strip)
set_tests_properties(crack_onset_strip_calibrated PROPERTIES LABELS verification ENVIRONMENT OMP_NUM_THREADS=1)

# The KGD reference solutions of the viscosity-regime validation (validation/kgd_viscosity):
# K- and M-vertex against the closed form, the published constants, mass balance and the
# lubrication residual (about 10 s).
add_test(NAME kgd_reference_solutions
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/validation/kgd_viscosity/test_kgd_solutions.py)
set_tests_properties(kgd_reference_solutions PROPERTIES LABELS verification)

# The folder layering of docs/architecture.md ("Layers"): no include goes to a lower layer.
add_test(NAME layers_follow_architecture
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layers_follow_architecture PROPERTIES LABELS unit)

# tools/plot.py on a short fluid run (the KGD-like example, 200 steps): the frame and series
# PNGs are written and are PNG files.
add_test(NAME plot_writes_pngs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/check_plot.py
                 $<TARGET_FILE:perifrac> ${CMAKE_SOURCE_DIR}/examples/kgd_injection.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/plot_check time.steps=200 output.frame_every=100)
set_tests_properties(plot_writes_pngs PROPERTIES LABELS output ENVIRONMENT OMP_NUM_THREADS=1)

# Every example passes `perifrac check` and runs a few steps, so none goes stale
# (examples/README.md). Dynamic cases: time.steps replaces their end_time; the static
# Sneddon case: a loose tolerance so that it converges (exit 0) within a few hundred
# iterations.
set(PERIFRAC_EXAMPLES fluid_fracture kgd_crack_flow plate_tension correspondence_plate contact_blocks
    dam_break_2d sneddon_crack kgd_injection borehole_3d)
foreach(example ${PERIFRAC_EXAMPLES})
  set(case ${CMAKE_SOURCE_DIR}/examples/${example}.yaml)
  if(example STREQUAL "sneddon_crack")
    set(short --set time.tolerance=1e-2 --set time.max_iterations=2000)
  else()
    set(short --set time.steps=20 --set output.frame_every=10)
  endif()
  add_test(NAME example_check_${example} COMMAND $<TARGET_FILE:perifrac> check ${case})
  add_test(NAME example_run_${example}
           COMMAND $<TARGET_FILE:perifrac> run ${case} ${short} --threads 1 --overwrite
                   -o ${CMAKE_CURRENT_BINARY_DIR}/examples/${example})
  set_tests_properties(example_check_${example} example_run_${example}
                       PROPERTIES LABELS examples ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()
# The default example as the quick start runs it, whole (~25 s on two threads): the crack
# grows and its fluid follows it to the tip (tests/examples/default_example.py).
add_test(NAME example_default_whole_run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/examples/default_example.py
                 $<TARGET_FILE:perifrac> ${CMAKE_SOURCE_DIR}/examples/fluid_fracture.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/examples/default_whole_run)
set_tests_properties(example_default_whole_run PROPERTIES LABELS examples TIMEOUT 600)

# The correspondence example whole (~1.5 s): its fracture must stay stable to the end (with
# G_s = 0.1 it went unstable after the crack had crossed, which 20 steps never reach).
add_test(NAME example_whole_run_correspondence_plate
         COMMAND $<TARGET_FILE:perifrac> run ${CMAKE_SOURCE_DIR}/examples/correspondence_plate.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/examples/correspondence_whole --overwrite)
set_tests_properties(example_whole_run_correspondence_plate PROPERTIES LABELS examples TIMEOUT 300)

# Distributed runs (issue 21): bit-identical to one rank at 2, 3 and 4 ranks (oversubscribed
# on this 2-core machine: correctness, not speed).
find_program(PERIFRAC_MPIRUN mpirun)
if(PERIFRAC_HAVE_MPI AND PERIFRAC_MPIRUN)
  set(rank_identity ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_identity.py)
  add_test(NAME mpi_identity_plate_crack
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_plate 2,3,4 --crack-across-ranks)
  add_test(NAME mpi_identity_lammps_cube
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/bench/cases/lps3d_cube.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_cube 2,3,4 --set time.steps=30)
  # Checkpoint at 3 ranks, restart at 2 (and 1 -> 3, 2 -> 1): the straight serial run's hash.
  add_test(NAME mpi_checkpoint_other_rank_count
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart
                   1200 600 3:2 1:3 2:1)
  # The bilinear softening law: the bonds' peak stretch stays with their owners and travels
  # in the checkpoint (written at 3 ranks, read at 2).
  add_test(NAME mpi_checkpoint_bilinear_law
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_bilinear
                   1200 600 3:2 -- --set materials.pmma.fracture_law=bilinear)
  # The static solver (exact global sums in the relaxation) with symmetry planes (each rank
  # makes the mirror images it holds): Sneddon's crack, and its checkpoints across rank counts.
  add_test(NAME mpi_identity_sneddon_static
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/sneddon_crack.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_sneddon 2,3,4)
  add_test(NAME mpi_checkpoint_static_mirrors
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/sneddon_crack.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_static
                   400 200 3:2 3:1 1:2 -- --set time.tolerance=1e-12)
  # Contact between bodies (contact/contact_ghosts: each rank's ghosts of its own, gathered
  # at every list build): two blocks thrown at each other with Zoltan's first cut in the gap
  # between them, so that every pair in contact joins two ranks (without the ghosts the
  # hash differs at 2 and 4 ranks); the disk thrown at a block of validation/contact_impact;
  # and a checkpoint written during the contact at one rank count, continued at another.
  set(contact_across ${CMAKE_CURRENT_SOURCE_DIR}/mpi/cases/contact_across_ranks.yaml)
  add_test(NAME mpi_identity_contact_across_ranks
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac> ${contact_across}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_contact_across 2,3,4)
  add_test(NAME mpi_identity_contact_impact
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/validation/contact_impact/case.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_contact_impact 2,3,4)
  add_test(NAME mpi_checkpoint_contact
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${contact_across} ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_contact 130 40 3:2 1:4 2:1)
  add_test(NAME mpi_identity_self_contact
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac> ${contact_across}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_self_contact 2,3,4 --set contact.self_contact=true)
  # The crack flow (coupling/crack_faces: the cells' ends gathered to every rank, the same
  # crack flow solved on each): validation/kgd's judged case at CI size (dx = 2 mm) to 3.5 ms,
  # the breakdown and the first millimetres of growth along the 2-rank cut at x = 0.1 m (the
  # points with damage >= 0.2 lie on two ranks at 2 and 4 ranks, on one at 3: measured with
  # --crack-across-ranks=0.2, not required here);
  # and its checkpoints across rank counts (examples/kgd_crack_flow.yaml, 4 mm).
  add_test(NAME mpi_identity_kgd_crack_flow
           COMMAND sh -c "/usr/bin/python3 ${CMAKE_SOURCE_DIR}/validation/kgd/judged_case.py ${CMAKE_CURRENT_BINARY_DIR}/mpi_kgd_ci.yaml && /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac> ${CMAKE_CURRENT_BINARY_DIR}/mpi_kgd_ci.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_kgd 2,3,4 --set time.steps=3500")
  add_test(NAME mpi_checkpoint_crack_flow
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/kgd_crack_flow.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_crack_flow
                   7000 5000 3:2 1:3)
  # The crack flow in 3D beside two symmetry planes: validation/penny_crack_flow's penny fed
  # at its centre (the check's dynamic run at CI size, 300 steps; 52 cells, their images'
  # bonds left out on every rank alike).
  add_test(NAME mpi_identity_penny_crack_flow
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/validation/penny_crack_flow/case.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_penny 2,3 --unset time.tolerance --unset time.max_iterations
                   --set time.solver=dynamic --set time.steps=300 --unset coupling.crack_inlet_pressure
                   --set coupling.crack_injection_rate=0.046 --set discretization.spacing=0.125
                   "--set" "coupling.crack_inlet=[0.0625, 0.0625, 0]")
  # The correspondence model: its B tensors and stabilisation factors travel with the
  # solid state; the notched plate's crack crosses the ranks.
  add_test(NAME mpi_identity_correspondence
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/correspondence_plate.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_correspondence 2,3,4 --crack-across-ranks)
  add_test(NAME mpi_overwrite_removes_pieces
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_overwrite.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_overwrite)
  add_test(NAME mpi_checkpoint_write_fault
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_checkpoint_fault.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_checkpoint_fault)
  add_test(NAME mpi_errors_collective
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_collective_error.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/plate_tension.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_errors)
  # The fluid of points (every rank holds it whole and sweeps its block of the families,
  # comm/row_share.hpp; its walls read the whole solid's view,
  # sync/whole_solid_view.hpp): the default example, the fluid-driven fracture whose
  # crack crosses the ranks; the dam break; the paper's KGD (fluid points injected into
  # the breaking rock); a checkpoint of the default example while the crack grows.
  add_test(NAME mpi_identity_fluid_fracture
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/fluid_fracture.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_fluid_fracture 2,3,4 --crack-across-ranks=0.3)
  add_test(NAME mpi_identity_dam_break
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/dam_break_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_dam_break 2,3,4)
  add_test(NAME mpi_identity_kgd_fluid_points
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/kgd_injection.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_kgd_points 2,3,4
                   --set time.end_time=0.003)
  add_test(NAME mpi_identity_borehole_3d  # 3D: the Shepard filter, the rock breaking (2,472 bonds)
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/borehole_3d.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_borehole_3d 2,3,4
                   --set time.steps=300)
  # The paper's Sneddon loading: water held at 17.5 MPa against the crack face of the
  # quarter model (validation/sneddon_crack's fluid variant at CI size, static solver); its
  # walls include the mirror images of the whole solid, which the view remakes.
  add_test(NAME mpi_identity_sneddon_fluid
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/validation/sneddon_crack/case.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_sneddon_fluid
                   2,3,4 "--set" "boundary_conditions=[]" "--set" "discretization.spacing=0.1"
                   "--set" "fluids=[{name: water, region: {box: {min: [-0.6, -0.6], max: [1.0, 0]}}, rho0: 998, sound_speed: 1500, tait_exponent: 7, hold_pressure: 17.5e6, C_RF: 0.01}]")
  # The sandstone case's set-up under MPI: validation/sandstone_injection's CI variant (the
  # rock, the steel tube, contact enabled between them, the oil in the borehole, the in-situ
  # confinement), its first 60 steps (no contact pair acts yet: contact forces with ranks
  # are the contact tests' above).
  file(STRINGS ${CMAKE_SOURCE_DIR}/validation/sandstone_injection/ci_overrides.txt sandstone_ci_sets)
  set(sandstone_ci_args)
  foreach(assignment IN LISTS sandstone_ci_sets)
    list(APPEND sandstone_ci_args --set ${assignment})
  endforeach()
  add_test(NAME mpi_identity_sandstone_ci
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/validation/sandstone_injection/case.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_sandstone_ci 2 ${sandstone_ci_args} --set time.steps=60)
  add_test(NAME mpi_checkpoint_fluid
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_restart.py $<TARGET_FILE:perifrac>
                   ${CMAKE_SOURCE_DIR}/examples/fluid_fracture.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart_fluid
                   10000 8000 3:2 1:3)
  # A dynamic fluid of points beside a symmetry plane: the floor's mirror images are walls
  # of the water, accelerating as their roots reflected.
  add_test(NAME mpi_identity_fluid_symmetry_plane
           COMMAND /usr/bin/python3 ${rank_identity} $<TARGET_FILE:perifrac>
                   ${CMAKE_CURRENT_SOURCE_DIR}/mpi/cases/fluid_beside_symmetry_plane.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_fluid_symmetry 2,3,4)
  # Every test of this block (named mpi_*), without a list to keep in step with it.
  get_property(directory_tests DIRECTORY PROPERTY TESTS)
  list(FILTER directory_tests INCLUDE REGEX "^mpi_")
  set_tests_properties(${directory_tests}
                       PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 600)  # a deadlock fails, not hangs
endif()
