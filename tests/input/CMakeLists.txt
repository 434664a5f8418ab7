# Bad input: every mistake is refused with one message that names the entry (exit status 1).
# (The functions are defined in ../CMakeLists.txt.)

# --- bad input: one clear message naming the entry, exit status 1 ------------------------
ifem_add_prm_test(NAME bad_unknown_entry EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_out_of_range EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_adaptation_fraction EXIT 1)
ifem_add_prm_test(NAME bad_quadrature_semi_implicit EXIT 1)
ifem_add_prm_test(NAME bad_consistent_inertia_nodes EXIT 1)
ifem_add_prm_test(NAME bad_refine_on_resume_adaptive EXIT 1)
ifem_add_prm_test(NAME bad_another_time_step_no_resume EXIT 1)
ifem_add_prm_test(NAME bad_refine_solid_on_resume EXIT 1)
ifem_add_prm_test(NAME bad_boundary_id EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_mesh_file EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_wrong_type EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_expression EXIT 1 DEBUG)
ifem_add_prm_test(NAME bad_solid_poisson_half EXIT 1 DEBUG)
# duplicated solid points (a mesh file with unmerged vertices) are refused (exit 1)
ifem_add_prm_test(NAME bad_solid_duplicate_points EXIT 1)
# a solid outside the fluid box is refused before the run
ifem_add_prm_test(NAME bad_solid_outside EXIT 1 DEBUG)
# --print-parameters lists every section and entry of every scene kind with its default,
# pattern and documentation (the reference of Fluid grid, Solid grid, Fluid, Solid, Coupling,
# IFEM, ...). A regression record, compared exactly: a change of an entry's name, default
# or documentation shows here and is regenerated on purpose.
ifem_add_script_test(NAME print_parameters LABEL input
  COMMAND bash -c "${_ifem} --print-parameters > printed.prm && ${NUMDIFF_EXECUTABLE} -q printed.prm ${CMAKE_CURRENT_SOURCE_DIR}/print_parameters.output && echo 'the same entries'"
  EXPECT "the same entries")
# entries bound to members: printed defaults, parsed values, "yes", a bad number refused
ifem_add_unit_test(NAME bound_parameters)
