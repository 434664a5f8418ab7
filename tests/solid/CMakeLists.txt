# The solid alone: materials, the patch test, CSM1, CSM3, an inverted element, Newmark.
# (The functions are defined in ../CMakeLists.txt.)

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
# --- solid: an inverted element stops the run (exit 2, last good state written)
ifem_add_prm_test(NAME solid_inverted_stops EXIT 2 DEBUG)
# --- solid: a Mooney-Rivlin disk (hyper_ball, curved rim) with Newmark's rule
ifem_add_prm_test(NAME solid_disk_newmark ABS 1e-10 REL 1e-6 DEBUG)
