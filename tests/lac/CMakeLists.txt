# Linear algebra: the direct MUMPS factorisation.
# (The functions are defined in ../CMakeLists.txt.)

# --- lac: MUMPS called directly: residuals of solves with A and A^T, several right-hand
# sides in one solve, selected entries of the inverse against unit-vector solves (each
# printed with one digit, ABS 1e-12 asserts it below 1e-12), a sum of entries (REL 1e-9,
# regression), a singular matrix's error; the same output on 2 ranks
ifem_add_unit_test(NAME mumps_factorisation ABS 1e-12 REL 1e-9 DEBUG)
ifem_add_unit_test(NAME mumps_factorisation NPROC 2 ABS 1e-12 REL 1e-9)
