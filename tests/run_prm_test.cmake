# Runs one test (see tests/CMakeLists.txt, examples/CMakeLists.txt) and compares its output:
# `ifem --no-timing name.prm` when PRM is given, otherwise the program IFEM alone (a unit
# test or a tutorial step, with the files INPUTS copied next to it).
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
# files the program reads from its working directory (a tutorial step's .prm)
foreach(_input ${INPUTS})
  file(COPY ${_input} DESTINATION ${WORKDIR})
endforeach()
if(PRM)
  get_filename_component(_prm_name ${PRM} NAME)
  # run on a copy, so that messages name the file without a machine-dependent path;
  # @SOURCE_DIR@ in a test's .prm is the tests folder (for mesh files)
  get_filename_component(SOURCE_DIR ${PRM} DIRECTORY)
  configure_file(${PRM} ${WORKDIR}/${_prm_name} @ONLY)
  set(_command ${IFEM} --no-timing ${_prm_name})
  # set-up runs first, in turn, in the same directory (e.g. the run whose checkpoint is
  # resumed); SETUP_PRM names them separated by commas
  string(REPLACE "," ";" _setups "${SETUP_PRM}")
  foreach(_setup ${_setups})
    configure_file(${SOURCE_DIR}/${_setup}.prm ${WORKDIR}/${_setup}.prm @ONLY)
  endforeach()
else()
  set(_command ${IFEM})
endif()
if(NOT NPROC EQUAL 0)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  set(ENV{OMPI_MCA_rmaps_base_oversubscribe} 1)
  set(_command ${MPIEXEC} -np ${NPROC} ${_command})
endif()

foreach(_setup ${_setups})
  set(_setup_command ${IFEM} --no-timing ${_setup}.prm)
  if(NOT NPROC EQUAL 0)
    set(_setup_command ${MPIEXEC} -np ${NPROC} ${_setup_command})
  endif()
  execute_process(COMMAND ${_setup_command}
    WORKING_DIRECTORY ${WORKDIR}
    OUTPUT_FILE ${WORKDIR}/setup_output_${_setup}
    ERROR_FILE ${WORKDIR}/setup_output_${_setup}
    RESULT_VARIABLE _setup_status)
  if(NOT _setup_status EQUAL 0)
    file(READ ${WORKDIR}/setup_output_${_setup} _setup_output)
    message(FATAL_ERROR "the set-up run ${_setup}.prm exited with status ${_setup_status}:\n${_setup_output}")
  endif()
endforeach()

if(NPROC EQUAL 0)
  execute_process(COMMAND ${_command}
    WORKING_DIRECTORY ${WORKDIR}
    OUTPUT_FILE ${WORKDIR}/output
    ERROR_FILE ${WORKDIR}/output
    RESULT_VARIABLE _status)
else()
  # mpirun forwards a rank's stdout and stderr through separate pipes, so their lines
  # interleave differently from run to run; what a run writes to stderr (the final error
  # message) is compared after its stdout
  execute_process(COMMAND ${_command}
    WORKING_DIRECTORY ${WORKDIR}
    OUTPUT_FILE ${WORKDIR}/stdout
    ERROR_FILE ${WORKDIR}/stderr
    RESULT_VARIABLE _status)
  file(READ ${WORKDIR}/stdout _stdout)
  file(READ ${WORKDIR}/stderr _stderr)
  file(WRITE ${WORKDIR}/output "${_stdout}${_stderr}")
endif()

file(READ ${WORKDIR}/output _output)
if(NOT "${_status}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "${IFEM} exited with status ${_status}, expected ${EXIT}. Output:\n${_output}")
endif()
# a run on several ranks that stops: mpirun's own notice (between lines of dashes, with
# job ids that change from run to run) is not part of what is compared
if(NOT NPROC EQUAL 0 AND NOT "${EXIT}" STREQUAL "0")
  string(FIND "${_output}" "\n--------------------------------------------------" _notice)
  if(_notice GREATER -1)
    string(SUBSTRING "${_output}" 0 ${_notice} _output)
    file(WRITE ${WORKDIR}/output "${_output}\n")
  endif()
endif()

execute_process(COMMAND ${NUMDIFF} -a ${ABS} -r ${REL} -s " \t\n=,:;<>[](){}^"
    ${EXPECTED} ${WORKDIR}/output
  OUTPUT_VARIABLE _diff
  RESULT_VARIABLE _diff_status)
if(NOT _diff_status EQUAL 0)
  message(FATAL_ERROR "output differs from ${EXPECTED} (numdiff -a ${ABS} -r ${REL}):\n${_diff}")
endif()
message(STATUS "output matches ${EXPECTED} (numdiff -a ${ABS} -r ${REL})")
