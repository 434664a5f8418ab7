# The failure path on 2 ranks (label failure).
# (The functions are defined in ../CMakeLists.txt.)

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
    ${CMAKE_CURRENT_SOURCE_DIR}/../ifem/falling_disk_short.prm
  EXPECT "failure path: yes")
ifem_add_prm_test(NAME failure_fluid_scene NPROC 2 EXIT 2)
ifem_add_prm_test(NAME failure_solid_scene NPROC 2 EXIT 2)
