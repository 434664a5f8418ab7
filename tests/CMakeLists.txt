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
# compared to 1e-4; the step, the cell and the exit status are asserted exactly.
ifem_add_prm_test(NAME stability_cavity_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_cavity_heavy_stops EXIT 2 ABS 1e-10 REL 1e-4)
# the explicit coupling's start-up guard (doc/stability.md): a time step above the bound
# and an excess density above its limit are refused; the solver chooses dt from the bound
ifem_add_prm_test(NAME stability_time_step_above_bound EXIT 1)
ifem_add_prm_test(NAME stability_excess_density_refused EXIT 1)
ifem_add_prm_test(NAME stability_time_step_from_bound ABS 1e-10 REL 1e-6)
# extreme cases (doc/stability.md): each runs or stops with a message, never with NaN
ifem_add_prm_test(NAME stability_thin_leaflet_coarse_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_soft_disk_inverts_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_lid_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_wall_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_re1000_short ABS 1e-10 REL 1e-6)
