# ifem's test suite. Every test runs the `ifem` application (or, for unit tests, a small
# program) and compares what it prints with a checked-in `.output` file through numdiff,
# with the tolerances stated in the test's registration below.
#
#   ifem_add_prm_test(NAME name [NPROC n] [EXIT code] [ABS a] [REL r] [DEBUG])
#
# runs `ifem --no-timing name.prm` in a fresh directory (with mpirun -np n when NPROC is
# given), checks the exit status (default 0) and compares stdout+stderr with name.output
# (name.mpirun=n.output for an MPI variant, when that file exists). With DEBUG, and when the
# build has IFEM_DEBUG_TESTS=ON, the same test runs a second time as name.debug with
# ifem_debug (deal.II's assertions on) against the same .output.
#
#   ifem_add_unit_test(NAME name [NPROC n] [ABS a] [REL r] [DEBUG])
#
# builds the program name.cc against the library, runs it (with mpirun -np n when NPROC is
# given) and compares what it prints with name.output (or name.mpirun=n.output) in the same
# way (with DEBUG also against the debug library, as name.debug).

find_program(NUMDIFF_EXECUTABLE numdiff REQUIRED)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)

function(ifem_add_prm_test)
  cmake_parse_arguments(T "DEBUG" "NAME;NPROC;EXIT;ABS;REL;PRM;SETUP" "" ${ARGN})
  if(NOT T_EXIT)
    set(T_EXIT 0)
  endif()
  if(NOT T_ABS)
    set(T_ABS 1e-10)
  endif()
  if(NOT T_REL)
    set(T_REL 1e-6)
  endif()
  if(NOT T_PRM)
    set(T_PRM ${T_NAME})
  endif()
  set(_test ${T_NAME})
  set(_expected ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.output)
  if(T_NPROC)
    set(_test ${T_NAME}.mpirun=${T_NPROC})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.mpirun=${T_NPROC}.output)
      set(_expected ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.mpirun=${T_NPROC}.output)
    endif()
  else()
    set(T_NPROC 0)
  endif()
  set(_variants ifem)
  if(T_DEBUG AND IFEM_DEBUG_TESTS)
    list(APPEND _variants ifem_debug)
  endif()
  foreach(_exe ${_variants})
    set(_name ${_test})
    if(_exe STREQUAL "ifem_debug")
      set(_name ${_test}.debug)
    endif()
    add_test(NAME ${_name}
      COMMAND ${CMAKE_COMMAND}
        -DIFEM=$<TARGET_FILE:${_exe}>
        -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/${T_PRM}.prm
        -DSETUP_PRM=${T_SETUP}
        -DEXPECTED=${_expected}
        -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${_name}
        -DNPROC=${T_NPROC}
        -DMPIEXEC=${MPIEXEC_EXECUTABLE}
        -DEXIT=${T_EXIT}
        -DABS=${T_ABS}
        -DREL=${T_REL}
        -DNUMDIFF=${NUMDIFF_EXECUTABLE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_prm_test.cmake)
    if(NOT T_NPROC EQUAL 0)
      set_tests_properties(${_name} PROPERTIES PROCESSORS ${T_NPROC})
    endif()
    set_tests_properties(${_name} PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

function(ifem_add_unit_test)
  cmake_parse_arguments(T "DEBUG" "NAME;ABS;REL;NPROC" "" ${ARGN})
  if(NOT T_ABS)
    set(T_ABS 1e-10)
  endif()
  if(NOT T_REL)
    set(T_REL 1e-6)
  endif()
  set(_expected ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.output)
  set(_suffix "")
  if(T_NPROC)
    set(_suffix .mpirun=${T_NPROC})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.mpirun=${T_NPROC}.output)
      set(_expected ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.mpirun=${T_NPROC}.output)
    endif()
  else()
    set(T_NPROC 0)
  endif()
  set(_variants release)
  if(T_DEBUG AND IFEM_DEBUG_TESTS)
    list(APPEND _variants debug)
  endif()
  foreach(_variant ${_variants})
    if(_variant STREQUAL "release")
      set(_exe test_${T_NAME})
      set(_name ${T_NAME}${_suffix})
      if(NOT TARGET ${_exe})
        add_executable(${_exe} ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.cc)
        target_link_libraries(${_exe} ifem_lib)
        deal_ii_setup_target(${_exe})
      endif()
    else()
      set(_exe test_${T_NAME}.g)
      set(_name ${T_NAME}${_suffix}.debug)
      if(NOT TARGET ${_exe})
        add_executable(${_exe} ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}.cc)
        target_link_libraries(${_exe} ifem_lib_debug)
        deal_ii_setup_target(${_exe} DEBUG)
      endif()
    endif()
    add_test(NAME ${_name}
      COMMAND ${CMAKE_COMMAND}
        -DIFEM=$<TARGET_FILE:${_exe}>
        -DEXPECTED=${_expected}
        -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${_name}
        -DNPROC=${T_NPROC}
        -DMPIEXEC=${MPIEXEC_EXECUTABLE}
        -DEXIT=0
        -DABS=${T_ABS}
        -DREL=${T_REL}
        -DNUMDIFF=${NUMDIFF_EXECUTABLE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_prm_test.cmake)
    if(NOT T_NPROC EQUAL 0)
      set_tests_properties(${_name} PROPERTIES PROCESSORS ${T_NPROC})
    endif()
    set_tests_properties(${_name} PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

# --- fluid: exact solutions (errors printed to 4 digits; rates to 2) ----------------------
ifem_add_prm_test(NAME kovasznay_convergence REL 1e-3 DEBUG)
# --- fluid: DFG 2D-1 on a coarse mesh, serial, 2 ranks, and the iterative solver --------
ifem_add_prm_test(NAME dfg_2d1_coarse REL 1e-6 DEBUG)
ifem_add_prm_test(NAME dfg_2d1_coarse NPROC 2 REL 1e-6 DEBUG)
# --- bad input: one clear message, exit status 1 -----------------------------------------
ifem_add_prm_test(NAME bad_unknown_entry EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_out_of_range EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_boundary_id EXIT 1 DEBUG)
# --- fluid: temporal order on the Taylor-Green vortex (errors to 4 digits) ----------------
ifem_add_prm_test(NAME taylor_green_bdf2_imex REL 1e-3)
ifem_add_prm_test(NAME taylor_green_bdf2_oseen REL 1e-3)
ifem_add_prm_test(NAME taylor_green_bdf2_newton REL 1e-3)
ifem_add_prm_test(NAME taylor_green_be_oseen REL 1e-3)
# --- fluid: the iterative solver reproduces the direct solver's errors ----------------------
ifem_add_prm_test(NAME taylor_green_fgmres REL 1e-3 DEBUG)
# --- fluid: boundary conditions and body force on exact (polynomial) solutions -----------
# The errors are round-off: compared with an absolute tolerance of 1e-10 (H1: 1e-8, set by
# FunctionParser's finite-difference gradients of the exact solution).
ifem_add_prm_test(NAME poiseuille_traction_symmetry ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME poiseuille_body_force ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME couette_3d ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME bad_mesh_file EXIT 1 DEBUG)
# --- a run that goes bad stops with exit status 2 and writes its last good state ----------
ifem_add_prm_test(NAME unstable_imex_stops EXIT 2 DEBUG)
ifem_add_prm_test(NAME gmsh_mesh ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME bad_wrong_type EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_expression EXIT 1 DEBUG)
# --- MPI: a transient run on 2 ranks gives the serial numbers -----------------------------
ifem_add_prm_test(NAME taylor_green_bdf2_imex NPROC 2 REL 1e-3)

# --- solid: every material (P(I) = 0, AD tangent against a central difference, frame
# indifference, small-strain limit, nu = 0.5 errors). The error figures are compared with an
# absolute tolerance of 1e-6: the test fails when one of them exceeds 1e-6. The small-strain
# difference is printed divided by the strain (it is O(strain): a number of order 1).
ifem_add_unit_test(NAME materials ABS 1e-6 REL 1e-6 DEBUG)
# --- solid: patch test on a distorted mesh, lumped mass, rigid motions, Eq. 23a's inertia
# term (errors printed with 1 digit, ABS 1e-10: each must stay below 1e-10)
ifem_add_unit_test(NAME solid_patch ABS 1e-10 REL 1e-8 DEBUG)
# --- solid alone: Turek-Hron CSM1 (static) and the start of CSM3 (dynamic), serial and on
# 2 ranks (the replicated solid, METIS-partitioned); displacements printed to 6 digits
ifem_add_prm_test(NAME csm1_coarse REL 1e-6 DEBUG)
ifem_add_prm_test(NAME csm1_coarse NPROC 2 REL 1e-6)
ifem_add_prm_test(NAME csm3_short REL 1e-6)
ifem_add_prm_test(NAME csm3_short NPROC 2 REL 1e-6)
# --- solid: bad input (exit 1) and an inverted element (exit 2, last good state written)
ifem_add_prm_test(NAME bad_solid_poisson_half EXIT 1 DEBUG)
# duplicated solid points (a mesh file with unmerged vertices) are refused (exit 1)
ifem_add_prm_test(NAME bad_solid_duplicate_points EXIT 1)
ifem_add_prm_test(NAME solid_inverted_stops EXIT 2 DEBUG)
# --- coupling: kernels on fixed meshes (reproduction, Peskin sums, adjointness, rates,
# errors); error figures printed with 1 digit and compared with ABS 1e-12 (each must stay
# below 1e-12); the interpolation errors to 3 digits (REL 1e-3)
ifem_add_unit_test(NAME coupling_kernels ABS 1e-12 REL 1e-3)
# --- coupling: a cloud moving across cells (and, on 2 ranks, across the subdomains): row
# sums stay 1 (ABS 1e-12), the interpolated values are the same with 1 and 2 ranks (REL
# 1e-10 on 12 digits), a point leaving the box stops the run naming it
ifem_add_unit_test(NAME coupling_moving ABS 1e-12 REL 1e-10 DEBUG)
ifem_add_unit_test(NAME coupling_moving NPROC 2 ABS 1e-12 REL 1e-10)
# --- solid: a Mooney-Rivlin disk (hyper_ball, curved rim) with Newmark's rule
ifem_add_prm_test(NAME solid_disk_newmark ABS 1e-10 REL 1e-6 DEBUG)

# IFEM scenes (issue 5): rest, the power identity, short runs of the paper's examples,
# the guards
ifem_add_prm_test(NAME ifem_neutral_rest ABS 1e-12 DEBUG)
ifem_add_prm_test(NAME falling_disk_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_stokes_coarse ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME bad_solid_outside EXIT 1 DEBUG)
ifem_add_prm_test(NAME ifem_leaves_domain_stops EXIT 2)
ifem_add_prm_test(NAME restart_resume SETUP restart_first_half ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME restart_wrong_time_step SETUP restart_first_half EXIT 1)
ifem_add_prm_test(NAME falling_disk_xdmf ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_xdmf NPROC 2 ABS 1e-10 REL 1e-6)
# (J of the inverted cell to 3 digits: it is the value of an exponentially growing
# instability, whose 5th digit changes with the BLAS's round-off)
ifem_add_prm_test(NAME leaflet_inverted_stops EXIT 2 ABS 1e-10 REL 1e-3)
ifem_add_prm_test(NAME falling_disk_local_refinement ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME leaflet_re1_st1_short ABS 1e-10 REL 1e-6)

# The semi-implicit coupling (issue 6): rest with a singular C, the power identity, the
# leaflet far above the explicit bound, the refusal on two ranks
ifem_add_prm_test(NAME ifem_neutral_rest_semi_implicit ABS 1e-12 DEBUG)
ifem_add_prm_test(NAME falling_disk_semi_implicit_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME leaflet_semi_implicit_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_gmres_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_points_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME semi_implicit_two_ranks_refused NPROC 2 EXIT 1)

# Stability on stiff and extreme cases (issue 7): the study's cavity scene at its default
# step, and the explicit excess-inertia instability above the density threshold stopping
# cleanly. The stopped run's figures (velocity, J) come from an instability that grows by
# a factor ~ 4 per step (alternating in sign) for 13 steps: round-off of ~ 1e-12 in the
# first fluid solves (it depends on the BLAS) is amplified ~ 7e7 times, so they are
# compared to 1e-4; the step and the exit status are asserted exactly.
ifem_add_prm_test(NAME stability_cavity_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_cavity_heavy_stops EXIT 2 ABS 1e-10 REL 1e-4)
# the explicit coupling's start-up guard (doc/stability.md): a sign-flip eigenvalue above
# 1 is refused, naming the time step (elasticity) or the density (excess inertia); the
# solver chooses dt from the elastic formula
ifem_add_prm_test(NAME stability_time_step_above_bound EXIT 1)
ifem_add_prm_test(NAME stability_excess_density_refused EXIT 1)
ifem_add_prm_test(NAME stability_time_step_from_bound ABS 1e-10 REL 1e-6)
# extreme cases (doc/stability.md): each runs or stops with a message, never with NaN
ifem_add_prm_test(NAME stability_thin_leaflet_coarse_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_soft_disk_inverts_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_lid_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_wall_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_re1000_short ABS 1e-10 REL 1e-6)

# The box may lie anywhere: the falling disk translated by (-1, -5) gives the untranslated
# run's numbers (falling_disk_translated.prm), serially and on 2 ranks
ifem_add_prm_test(NAME falling_disk_translated ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_translated NPROC 2 ABS 1e-10 REL 1e-6)

# --- bench scripts (contrib/bench/): a smoke run of each on a tiny input, label `bench`,
# so that a change that breaks a bench fails here. Each checks the exit status and that
# the script prints its figures (the regular expressions); where the input has a known
# answer (the references, a run compared with itself) the figure is asserted.
#
#   ifem_add_script_test(NAME name LABEL label [PROCESSORS n] COMMAND arg ... EXPECT regex ...)
#
# runs the command (arguments joined by ^ for tests/run_bench_smoke.cmake) in a fresh
# directory with IFEM, BENCH (bench_coupling_cost) and OUT set, and requires exit status 0
# and a match of every regular expression.
set(IFEM_BENCH ${CMAKE_SOURCE_DIR}/contrib/bench)
find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
function(ifem_add_script_test)
  cmake_parse_arguments(T "" "NAME;LABEL;PROCESSORS" "COMMAND;EXPECT" ${ARGN})
  string(JOIN "^" _command ${T_COMMAND})
  string(JOIN "~" _expect ${T_EXPECT})
  add_test(NAME ${T_NAME}
    COMMAND ${CMAKE_COMMAND}
      -DIFEM=$<TARGET_FILE:ifem>
      -DBENCH=$<TARGET_FILE:bench_coupling_cost>
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}
      "-DCOMMAND=${_command}"
      "-DEXPECT=${_expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_smoke.cmake)
  set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT 300)
  if(T_PROCESSORS)
    set_tests_properties(${T_NAME} PROPERTIES PROCESSORS ${T_PROCESSORS})
  endif()
endfunction()
function(ifem_add_bench_test)
  cmake_parse_arguments(T "" "NAME" "COMMAND;EXPECT" ${ARGN})
  ifem_add_script_test(NAME bench_${T_NAME} LABEL bench COMMAND ${T_COMMAND} EXPECT ${T_EXPECT})
endfunction()
set(_py ${SYSTEM_PYTHON3})
set(_ifem $<TARGET_FILE:ifem>)

# the references: Eq. 24 and the exact Stokes value of benchmarks.md, section 1
ifem_add_bench_test(NAME falling_disk_reference
  COMMAND ${_py} ${IFEM_BENCH}/falling_disk_reference.py
  EXPECT "eq24 1\\.75234" "exact 1\\.75369")
ifem_add_bench_test(NAME coupling_cost
  COMMAND bash ${IFEM_BENCH}/coupling_cost.sh fe 1000 ""
  EXPECT "fe +[0-9]+ +1000 +[0-9]+")
ifem_add_bench_test(NAME csm1
  COMMAND bash ${IFEM_BENCH}/csm1.sh 0 1
  EXPECT "level +DoFs" "0 +[0-9]+ +-[0-9.e-]+ +[0-9.e-]+ +-[0-9.e-]+")
ifem_add_bench_test(NAME dfg_2d1
  COMMAND bash ${IFEM_BENCH}/dfg_2d1.sh 0
  EXPECT "0 +[0-9]+ +5\\.[0-9]+ +[0-9.e+-]+ +[0-9.]+ ")
ifem_add_bench_test(NAME imex_step_cost
  COMMAND bash ${IFEM_BENCH}/imex_step_cost.sh 0 20
  EXPECT "0 +[0-9]+ +[0-9.]+ ")
# csm3.py on a short coarse run of its scene (three swings); dfg_2d2.py on a synthetic
# series with a known answer (tests/bench_inputs/dfg_2d2_synthetic.py: St = 0.3, cL,max = 1,
# cD,max = 3.24), since the shedding takes too long to develop for a smoke test
ifem_add_bench_test(NAME csm3
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/csm3.prm --no-timing --set 'Solid/Degree=1' --set 'Time/End time=3.5' --set 'Time/Time step=0.01' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log && ${_py} ${IFEM_BENCH}/csm3.py run/solid_points.csv"
  EXPECT "u_y" "[Ff]requency")
ifem_add_bench_test(NAME dfg_2d2
  COMMAND bash -c "${_py} ${CMAKE_CURRENT_SOURCE_DIR}/bench_inputs/dfg_2d2_synthetic.py > series.csv && ${_py} ${IFEM_BENCH}/dfg_2d2.py series.csv 1"
  EXPECT "cD,max = 3\\.2400" "cL,max = 1\\.0000" "St     = 0\\.3000")
# the falling-disk scripts on a coarse Stokes disk over a few steps
set(_coarse_disk "--set 'Fluid grid/Arguments=10, 25 : 0, 0 : 2, 5 : true' --set 'Solid grid/Initial global refinements=2'")
ifem_add_bench_test(NAME falling_disk_richardson
  COMMAND bash -c "END_TIME=0.012 T0=0.004 SETS=\"--set 'Fluid grid/Arguments=10, 25 : 0, 0 : 2, 5 : true'\" bash ${IFEM_BENCH}/falling_disk_richardson.sh"
  EXPECT "level 1: v_t = [0-9.]+" "level 2: v_t = [0-9.]+" "Richardson 2 v2 - v1 = [0-9.]+ .*against the exact Stokes value \\(1\\.75369")
ifem_add_bench_test(NAME falling_disk_study
  COMMAND bash -c "printf '%s\\n' \"coarse rkpm | ${_coarse_disk} --set Time/End\\ time=0.012 --set Time/Time\\ step=2e-4\" > cases && T0=0.004 bash ${IFEM_BENCH}/falling_disk_study.sh cases"
  EXPECT "coarse rkpm +[0-9]+ +[0-9]+ +[0-9.]+ +[-+0-9.]+%")
ifem_add_bench_test(NAME falling_disk_figures
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/falling_disk_stokes.prm --no-timing ${_coarse_disk} --set 'Time/End time=0.004' --set 'Time/Time step=2e-4' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log && ${_py} ${IFEM_BENCH}/falling_disk_figures.py velocity velocity.png 10 coarse=run/solid_quantities.csv && test -s velocity.png && echo figure written"
  EXPECT "figure written")
# the leaflet's scripts on a few semi-implicit steps; tip_difference.py compares the run
# with itself (difference exactly 0)
set(_leaflet_run "${_ifem} ${CMAKE_SOURCE_DIR}/prm/leaflet.prm --no-timing --set 'Time/End time=0.01' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log")
ifem_add_bench_test(NAME leaflet_figures
  COMMAND bash -c "${_leaflet_run} && ${_py} ${IFEM_BENCH}/leaflet_figures.py tip.png run=run/solid_quantities.csv && test -s tip.png && echo figure written"
  EXPECT "max \\|u\\|" "figure written")
ifem_add_bench_test(NAME tip_difference
  COMMAND bash -c "${_leaflet_run} && ${_py} ${IFEM_BENCH}/tip_difference.py run/solid_quantities.csv run/solid_quantities.csv"
  EXPECT "run/solid_quantities.csv +[0-9.e+-]+ +0\\.00%")
ifem_add_bench_test(NAME openifem_leaflet_study
  COMMAND bash -c "echo 'short | --set Time/End\\ time=0.02' > cases && bash ${IFEM_BENCH}/openifem_leaflet_study.sh cases"
  EXPECT "short +[0-9]+ +[0-9]+ +[-0-9.e]+ +[-0-9.e]+")
ifem_add_bench_test(NAME stability_study
  COMMAND bash -c "JOBS=1 bash ${IFEM_BENCH}/stability_study.sh smoke"
  EXPECT "== smoke")
ifem_add_bench_test(NAME sign_flip_check
  COMMAND ${_py} ${IFEM_BENCH}/sign_flip_check.py --ifem ${_ifem} --only "cavity BE rho_s 2.5 ref 3 fluid 8"
  EXPECT "1 of 1 cases sorted right")

# --- coupled answers against independent expectations -----------------------------------
# The Stokes falling disk against the exact Stokes terminal velocity (1.00077 x Eq. 24,
# benchmarks.md section 1) by the two-run recipe of contrib/bench/falling_disk_richardson.sh
# (the FE kernel on the shipped mesh refined locally once and twice, Aitken in time,
# Richardson in the mesh size): asserted within 0.5 % (measured -0.24 %; the interface's
# first-order error is 3.3 % and 1.7 % in the two runs, so a broken coupling, kernel or
# extrapolation lands far outside the band). About 35 s on 2 cores.
ifem_add_script_test(NAME falling_disk_richardson_within LABEL coupled PROCESSORS 2
  COMMAND bash -c "WITHIN=0.5 bash ${IFEM_BENCH}/falling_disk_richardson.sh"
  EXPECT "within 0.5 % of the exact Stokes value: yes")
# The explicit and the semi-implicit coupling converge to each other as dt halves, at the
# first order of the explicit coupling's lag (contrib/bench/scheme_convergence.py): the
# coarse falling disk of falling_disk_short.prm to t = 0.008 at dt = 4e-4, 2e-4, 1e-4; the
# gap in the centroid's velocity (4.2e-2, 2.1e-2, 1.1e-2) halves with dt, observed order
# 0.98 (0.99 at 5e-5), asserted 1 +- 0.15.
ifem_add_script_test(NAME scheme_convergence LABEL coupled
  COMMAND ${_py} ${IFEM_BENCH}/scheme_convergence.py --ifem ${_ifem} --steps 4e-4,2e-4,1e-4
    --set "Fluid grid/Arguments=20, 50 : 0, 0 : 2, 5 : true"
    --set "Solid grid/Initial global refinements=2" --expect-order 1 --tolerance 0.15
  EXPECT "expected 1.0 \\+- 0.15: yes")
# A free, neutrally buoyant disk at the centre of a plane Couette flow translates with the
# fluid (its centre at rest, to round-off) and rotates at half the shear rate (creeping-flow
# theory, benchmarks.md section 7), each rim point within 1 % (couette_disk_rotation.prm says
# why the band; measured within 0.04 %)
ifem_add_script_test(NAME couette_disk_rotation LABEL coupled
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/couette_disk_rotation.py ${_ifem}
    ${CMAKE_CURRENT_SOURCE_DIR}/couette_disk_rotation.prm
  EXPECT "creeping-flow theory: yes")

# After an impulsive start (the leaflet's inflow switched on at t = 0) the explicit and the
# semi-implicit coupling agree as dt -> 0 (impulsive_start_agreement.py: the coarse leaflet
# to t = 0.004, explicit dt = 5e-6, semi-implicit 2.5e-5): the tip's u_y within 0.1 %
# (measured 0.053 %), u_x within 3 % (1.8 %); before the fix of doc/fluid.md 1.2 % and 47 %.
ifem_add_script_test(NAME impulsive_start_agreement LABEL coupled
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/impulsive_start_agreement.py ${_ifem}
    ${CMAKE_CURRENT_SOURCE_DIR}/leaflet_impulsive_start.prm
  EXPECT "agree: yes")

# A failure inside a time step (a deal.II exception, injected by Failures/Inject failure
# ...) on 2 ranks: the step undone on every rank, the last good state written, one message,
# exit status 2, no hang (StepAgreement). The IFEM scene (failure_injection.py): the last
# record equals that of an uninterrupted run to the failed step's start (1e-12), and the
# checkpoint written at the failure resumes to the uninterrupted run's end (1e-12), whether
# both ranks fail or one; a rank failing alone before a collective call ends the job after
# the 2 s agreement timeout. The fluid and the solid scene: the run stops after the last
# good step (the output's "run stopped/aborted after t = ...").
ifem_add_script_test(NAME failure_injection LABEL failure PROCESSORS 2
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/failure_injection.py ${_ifem} ${MPIEXEC_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/falling_disk_short.prm
  EXPECT "failure path: yes")
ifem_add_prm_test(NAME failure_fluid_scene NPROC 2 EXIT 2)
ifem_add_prm_test(NAME failure_solid_scene NPROC 2 EXIT 2)
