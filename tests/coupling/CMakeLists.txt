# The coupling operator: kernels on fixed meshes and a moving cloud of points.
# (The functions are defined in ../CMakeLists.txt.)

# --- coupling: kernels on fixed meshes (reproduction, Peskin sums, adjointness, rates,
# errors); error figures printed with 1 digit and compared with ABS 1e-12 (each must stay
# below 1e-12); the interpolation errors to 3 digits (REL 1e-3)
ifem_add_unit_test(NAME coupling_kernels ABS 1e-12 REL 1e-3)
# --- coupling: a cloud moving across cells (and, on 2 ranks, across the subdomains): row
# sums stay 1 (ABS 1e-12), the interpolated values are the same with 1 and 2 ranks (REL
# 1e-10 on 12 digits), a point leaving the box stops the run naming it
ifem_add_unit_test(NAME coupling_moving ABS 1e-12 REL 1e-10 DEBUG)
ifem_add_unit_test(NAME coupling_moving NPROC 2 ABS 1e-12 REL 1e-10)
# --- coupling: RKPM across a refinement level jump, dilation per cell and continuous:
# reproduction to round-off either way (ABS 1e-12), the weights' jump across the level
# boundary and their slope along a path across it (yes/no against stated bounds); on 2 ranks
# the same lines (the jump and the hanging vertices on a subdomain boundary)
ifem_add_unit_test(NAME coupling_level_jump ABS 1e-12 REL 1e-3 DEBUG)
ifem_add_unit_test(NAME coupling_level_jump NPROC 2 ABS 1e-12 REL 1e-3)
