# Linear algebra: the direct MUMPS factorisation.
# (The functions are defined in ../CMakeLists.txt.)

# --- lac: MUMPS called directly: residuals of solves with A and A^T, several right-hand
# sides in one solve, selected entries of the inverse against unit-vector solves (each
# printed with one digit, ABS 1e-12 asserts it below 1e-12), a sum of entries (REL 1e-9,
# regression), a singular matrix's error; the same output on 2 ranks
ifem_add_unit_test(NAME mumps_factorisation ABS 1e-12 REL 1e-9 DEBUG)
ifem_add_unit_test(NAME mumps_factorisation NPROC 2 ABS 1e-12 REL 1e-9)

# --- lac: the capacitance solver against a direct solve of the assembled J + P^T C P over
# 20 steps of a moving, stiff added operator, in either space, with the dense LU reused and
# not (the difference printed with one digit, ABS 1e-9 asserts it below 1e-9; the counts of
# LU factorisations and the band's size are regression values); the same output on 2 ranks
ifem_add_unit_test(NAME capacitance_solver ABS 1e-9 REL 1e-9)
ifem_add_unit_test(NAME capacitance_solver NPROC 2 ABS 1e-9 REL 1e-9)

# --- lac: the measured choice between the capacitance path and GMRES (SolvePathChoice) on
# model costs: the stints against the rule worked out by hand in the test's comments (trials
# ended early included), the choice following a change of costs, the overhead of the trials
# (printed with two digits)
ifem_add_unit_test(NAME solve_path_choice ABS 0 REL 0)

# --- lac: the GMRES path of the added operator's solver against a direct solve of the
# assembled J + P^T C P over 20 steps of the moving chain, with C symmetric and with a skew
# part (the factorisation, GMRES's preconditioner, then takes C's symmetric part with MUMPS:
# "all" of them, asserted; with Amesos_Klu "none"); the difference printed with one digit,
# ABS 1e-9 asserts it below 1e-9; the counts are regression values; the same output on 2
# ranks
ifem_add_unit_test(NAME added_operator_gmres ABS 1e-9 REL 0)
ifem_add_unit_test(NAME added_operator_gmres NPROC 2 ABS 1e-9 REL 0)
