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

# The tests live in one folder per module (lac, fluid, solid, coupling, ifem, stability, input,
# failure, bench); each registers its own in its CMakeLists.txt with the functions below, its
# files (.prm, .cc, .output, scripts, meshes) next to it.

set(IFEM_TEST_DRIVERS ${CMAKE_CURRENT_SOURCE_DIR})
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
        -P ${IFEM_TEST_DRIVERS}/run_prm_test.cmake)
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
        -P ${IFEM_TEST_DRIVERS}/run_prm_test.cmake)
    if(NOT T_NPROC EQUAL 0)
      set_tests_properties(${_name} PROPERTIES PROCESSORS ${T_NPROC})
    endif()
    set_tests_properties(${_name} PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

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
      -P ${IFEM_TEST_DRIVERS}/run_bench_smoke.cmake)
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

foreach(_folder lac fluid input solid coupling ifem stability bench failure)
  add_subdirectory(${_folder})
endforeach()
