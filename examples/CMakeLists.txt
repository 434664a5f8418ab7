# The tutorial steps: examples/step-N/step-N.cc, each a program against the library (not
# the `ifem` scene runner), with its parameter file step-N.prm and its documentation in
# step-N/doc/ (intro.dox, results.dox); a step that needs no parameters has no .prm. Each
# runs in ctest (label `tutorial`) in a fresh directory holding its .prm, and what it
# prints is compared with step-N.output by numdiff with the tolerances registered below
# (tests/run_prm_test.cmake).
#
#   ifem_add_tutorial_step(NAME step-N ABS a REL r [LIBRARY ifem_app])

function(ifem_add_tutorial_step)
  cmake_parse_arguments(T "" "NAME;ABS;REL;LIBRARY" "" ${ARGN})
  if(NOT T_LIBRARY) # the method's library; LIBRARY ifem_app for the scene runner's
    set(T_LIBRARY ifem_lib)
  endif()
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME})
  set(_inputs "")
  if(EXISTS ${_dir}/${T_NAME}.prm) # a step without parameters has none
    set(_inputs ${_dir}/${T_NAME}.prm)
  endif()
  add_executable(${T_NAME} ${_dir}/${T_NAME}.cc)
  target_link_libraries(${T_NAME} ${T_LIBRARY})
  deal_ii_setup_target(${T_NAME})
  add_test(NAME tutorial_${T_NAME}
    COMMAND ${CMAKE_COMMAND}
      -DIFEM=$<TARGET_FILE:${T_NAME}>
      -DINPUTS=${_inputs}
      -DEXPECTED=${_dir}/${T_NAME}.output
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/tutorial_${T_NAME}
      -DNPROC=0
      -DEXIT=0
      -DABS=${T_ABS}
      -DREL=${T_REL}
      -DNUMDIFF=${NUMDIFF_EXECUTABLE}
      -P ${CMAKE_SOURCE_DIR}/tests/run_prm_test.cmake)
  set_tests_properties(tutorial_${T_NAME} PROPERTIES LABELS tutorial TIMEOUT 300)
endfunction()

# step-1: the Taylor-Hood fluid alone on DFG 2D-1, drag, lift and pressure difference on
# three meshes against the reference values. The printed errors are against John &
# Matthies' values; the expected output's numbers are this program's (a regression, to
# 1e-6 relative: the direct solver's round-off is 1e-12).
ifem_add_tutorial_step(NAME step-1 ABS 1e-9 REL 1e-6)

# step-2: the Lagrangian solid alone on Turek-Hron CSM1, the tip displacement on three
# meshes against the reference, and Eq. 23a's nodal force at the equilibrium: zero at the
# free nodes (printed with one digit; ABS 1e-9 asserts it below 1e-9 of the weight: Newton's
# tolerance is 1e-10) and the weight at the clamp (a conservation identity, to 1e-6). The
# displacements are this program's (a regression, 1e-6 relative; their errors against the
# reference are printed).
ifem_add_tutorial_step(NAME step-2 ABS 1e-9 REL 1e-6)

# step-3: the kernels (RKPM, Peskin, FE) between a disk's 337 points and a uniform and a
# distorted 16 x 16 fluid mesh: reproduction of constants and linear fields, the transposes
# (power) and the momentum of the spread force, all printed with one digit (ABS 1e-11
# asserts each below 1e-11: the FE kernel's inversion of the mapping on a distorted cell is
# good to about 1e-12), and the interpolation error of a smooth field (a regression,
# 1e-6 relative) and the support's size; Peskin refused on the distorted mesh.
ifem_add_tutorial_step(NAME step-3 ABS 1e-11 REL 1e-6)

# step-4: the IFEM loop of Eqs. 23a-f written out, the falling disk in creeping flow. What
# it prints is the terminal velocity and its error against Eq. 24 (theory, computed from
# the scene's numbers), for the RKPM and the FE kernel on the coarsest mesh. These are
# first-order interface errors of -16 % and -10 % (the results page has their convergence):
# the velocities are this program's (a regression, 1e-6 relative: the direct solver's
# round-off), and the same to 1e-6 as the `ifem` runner's on
# prm/falling_disk_stokes_uniform.prm at the same time step (the results page).
ifem_add_tutorial_step(NAME step-4 ABS 1e-9 REL 1e-6)

# step-5: the explicit coupling's limits and the semi-implicit coupling on OpenIFEM's
# leaflet. The explicit runs' outcomes (the step a run stops in, with the library's
# message) are what the printed sign-flip eigenvalues predict (above 1: stopped; the BDF2
# run's slow growth is the start-up report's note); the eigenvalues, speeds and tip
# positions are a regression (1e-6 relative). The semi-implicit run's power identity is
# printed with one digit: ABS 1e-9 asserts it below 1e-9 (measured 1e-13 ... 1e-12, which
# changes between runs with the capacitance solver's timed choices).
ifem_add_tutorial_step(NAME step-5 ABS 1e-9 REL 1e-6)

# step-6: the scene runner's classes on eight variations of the stability study's scene.
# The outcomes (ran, refused naming an entry, stopped in a step) follow the guard's rule on
# the printed eigenvalues; the area changes of the runs that end are what
# incompressibility leaves (4e-10 ... 9e-8, compared to 1e-9 absolute; the soft
# neo-Hookean disk's 6 % drift is the results page's point, a regression); eigenvalues and
# states are a regression (1e-6 relative).
ifem_add_tutorial_step(NAME step-6 ABS 1e-9 REL 1e-6 LIBRARY ifem_app)
