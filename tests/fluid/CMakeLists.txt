# The fluid alone: exact solutions, DFG 2D-1, temporal orders, boundary conditions, MPI.
# (The functions are defined in ../CMakeLists.txt.)

# --- fluid: exact solutions (errors printed to 4 digits; rates to 2) ----------------------
ifem_add_prm_test(NAME kovasznay_convergence REL 1e-3 DEBUG)
# --- fluid: DFG 2D-1 on a coarse mesh, serial, 2 ranks, and the iterative solver --------
ifem_add_prm_test(NAME dfg_2d1_coarse REL 1e-6 DEBUG)
ifem_add_prm_test(NAME dfg_2d1_coarse NPROC 2 REL 1e-6 DEBUG)
# --- fluid: temporal order on the Taylor-Green vortex (errors to 4 digits) ----------------
ifem_add_prm_test(NAME taylor_green_bdf2_imex REL 1e-3)
ifem_add_prm_test(NAME taylor_green_bdf2_oseen REL 1e-3)
ifem_add_prm_test(NAME taylor_green_bdf2_newton REL 1e-3)
ifem_add_prm_test(NAME taylor_green_be_oseen REL 1e-3)
# --- fluid: the iterative solver reproduces the direct solver's errors ----------------------
ifem_add_prm_test(NAME taylor_green_fgmres REL 1e-3 DEBUG)
# ... on 2 ranks: the blocks of the preconditioner renumbered across ranks (the same errors)
ifem_add_prm_test(NAME taylor_green_fgmres NPROC 2 REL 1e-3 DEBUG)
# --- fluid: boundary conditions and body force on exact (polynomial) solutions -----------
# The errors are round-off: compared with an absolute tolerance of 1e-10 (H1: 1e-8, set by
# FunctionParser's finite-difference gradients of the exact solution).
ifem_add_prm_test(NAME poiseuille_traction_symmetry ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME poiseuille_body_force ABS 1e-8 DEBUG)
ifem_add_prm_test(NAME couette_3d ABS 1e-8 DEBUG)
# --- a run that goes bad stops with exit status 2 and writes its last good state ----------
ifem_add_prm_test(NAME unstable_imex_stops EXIT 2 DEBUG)
ifem_add_prm_test(NAME gmsh_mesh ABS 1e-8 DEBUG)
# --- MPI: a transient run on 2 ranks gives the serial numbers -----------------------------
ifem_add_prm_test(NAME taylor_green_bdf2_imex NPROC 2 REL 1e-3)
# --- fluid: the state across a regrid (refine, coarsen back): energy, ||div v|| and the wall
# flux the same to round-off (ABS 1e-12 on the printed relative differences), two steps with a
# round trip between them equal to two without, a step on the refined mesh (regression
# values, 6 and 2 digits); on 2 ranks the same lines
ifem_add_unit_test(NAME fluid_regrid ABS 1e-12 REL 1e-6 DEBUG)
ifem_add_unit_test(NAME fluid_regrid NPROC 2 ABS 1e-12 REL 1e-6)
# --- the Turek-Hron channel: area and boundary lengths against the exact geometry (relative
# errors printed with one digit; ABS 5e-6 bounds each below 7e-6, the cylinder's measured
# 2e-6), deal.II's channel at length 2.2 (cell counts), the input errors
ifem_add_unit_test(NAME long_channel_grid ABS 5e-6 REL 0)
