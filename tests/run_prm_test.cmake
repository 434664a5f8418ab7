# Runs one test (see tests/CMakeLists.txt) and compares its output: `ifem --no-timing
# name.prm` when PRM is given, otherwise the unit-test program IFEM alone.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
if(PRM)
  get_filename_component(_prm_name ${PRM} NAME)
  # run on a copy, so that messages name the file without a machine-dependent path;
  # @SOURCE_DIR@ in a test's .prm is the tests folder (for mesh files)
  get_filename_component(SOURCE_DIR ${PRM} DIRECTORY)
  configure_file(${PRM} ${WORKDIR}/${_prm_name} @ONLY)
  set(_command ${IFEM} --no-timing ${_prm_name})
else()
  set(_command ${IFEM})
endif()
if(NOT NPROC EQUAL 0)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  set(ENV{OMPI_MCA_rmaps_base_oversubscribe} 1)
  set(_command ${MPIEXEC} -np ${NPROC} ${_command})
endif()

execute_process(COMMAND ${_command}
  WORKING_DIRECTORY ${WORKDIR}
  OUTPUT_FILE ${WORKDIR}/output
  ERROR_FILE ${WORKDIR}/output
  RESULT_VARIABLE _status)

file(READ ${WORKDIR}/output _output)
if(NOT "${_status}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "${IFEM} exited with status ${_status}, expected ${EXIT}. Output:\n${_output}")
endif()

execute_process(COMMAND ${NUMDIFF} -a ${ABS} -r ${REL} -s " \t\n=,:;<>[](){}^"
    ${EXPECTED} ${WORKDIR}/output
  OUTPUT_VARIABLE _diff
  RESULT_VARIABLE _diff_status)
if(NOT _diff_status EQUAL 0)
  message(FATAL_ERROR "output differs from ${EXPECTED} (numdiff -a ${ABS} -r ${REL}):\n${_diff}")
endif()
message(STATUS "output matches ${EXPECTED} (numdiff -a ${ABS} -r ${REL})")
