# Runs one bench script's smoke test (see tests/CMakeLists.txt, ifem_add_bench_test): the
# command COMMAND (its arguments separated by ^) in a fresh WORKDIR, with IFEM and BENCH_COUPLING_COST in the
# environment; fails unless it exits with status 0 and its output matches every regular
# expression of EXPECT (a ~-separated list, each matched on its own).
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
set(ENV{IFEM} ${IFEM})
set(ENV{BENCH} ${BENCH})
set(ENV{OUT} ${WORKDIR}/out)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
set(ENV{OMPI_MCA_rmaps_base_oversubscribe} 1)
string(REPLACE "^" ";" _command "${COMMAND}")
execute_process(COMMAND ${_command}
  WORKING_DIRECTORY ${WORKDIR}
  OUTPUT_VARIABLE _output
  ERROR_VARIABLE _output
  RESULT_VARIABLE _status)
message("${_output}")
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "the bench script exited with status ${_status}")
endif()
string(REPLACE "~" ";" _expect "${EXPECT}")
foreach(_regex ${_expect})
  if(NOT _output MATCHES "${_regex}")
    message(FATAL_ERROR "the bench script's output does not match '${_regex}'")
  endif()
endforeach()
