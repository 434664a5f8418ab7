# IFEM scenes: rest, the power identity, the paper's examples, restart, the semi-implicit
# coupling, and the coupled answers against independent expectations (label coupled).
# (The functions are defined in ../CMakeLists.txt.)

# IFEM scenes (issue 5): rest, the power identity, short runs of the paper's examples,
# the guards
ifem_add_prm_test(NAME ifem_neutral_rest ABS 1e-12 DEBUG)
ifem_add_prm_test(NAME falling_disk_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_stokes_coarse ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME ifem_leaves_domain_stops EXIT 2)
ifem_add_prm_test(NAME restart_resume SETUP restart_first_half ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME restart_late_start SETUP restart_late_start_first_half ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_wrong_time_step SETUP restart_first_half EXIT 1)
ifem_add_prm_test(NAME restart_past_end SETUP restart_first_half EXIT 1)
ifem_add_prm_test(NAME restart_new_time_step SETUP restart_first_half ABS 1e-10 REL 1e-6)
# the fluid grid refined on resume (Checkpoint/Refine fluid on resume), and the checkpoint
# of such a run resumed on a grid made with the refinement
ifem_add_prm_test(NAME restart_refined SETUP restart_refined_first_half ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_refined SETUP restart_refined_first_half NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_refined_resume
  SETUP restart_refined_first_half,restart_refined_half ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_refined_unstable SETUP restart_first_half EXIT 1)
ifem_add_prm_test(NAME restart_refined_solid SETUP restart_coarse_solid_first_half
  ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_refined_solid SETUP restart_coarse_solid_first_half NPROC 2
  ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_refined_solid_wrong_level SETUP restart_coarse_solid_first_half
  EXIT 1)
ifem_add_prm_test(NAME falling_disk_xdmf ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_xdmf NPROC 2 ABS 1e-10 REL 1e-6)
# (J of the inverted cell to 3 digits: it is the value of an exponentially growing
# instability, whose 5th digit changes with the BLAS's round-off)
ifem_add_prm_test(NAME leaflet_inverted_stops EXIT 2 ABS 1e-10 REL 1e-3)
ifem_add_prm_test(NAME falling_disk_local_refinement ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME leaflet_re1_st1_short ABS 1e-10 REL 1e-6)

# The semi-implicit coupling (issue 6): rest with a singular C, the power identity, the
# leaflet far above the explicit bound; on two ranks (issue 18) the same expected output
# as on one
ifem_add_prm_test(NAME ifem_neutral_rest_semi_implicit ABS 1e-12 DEBUG)
ifem_add_prm_test(NAME falling_disk_semi_implicit_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME leaflet_semi_implicit_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_gmres_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_quadrature_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_quadrature_lumped_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_quadrature_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_points_short ABS 1e-10 REL 1e-6)
# the path chosen by measured cost, both paths taken (the same numbers as the two above)
ifem_add_prm_test(NAME leaflet_semi_implicit_by_cost_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_by_cost_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_semi_implicit_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_short NPROC 2 ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME leaflet_semi_implicit_gmres_short NPROC 2 ABS 1e-10 REL 1e-6)
# the tangent stiffness kept while the strain changes little, and a restart that continues
# with the kept tangent (its step-20 and final lines are the uninterrupted run's)
ifem_add_prm_test(NAME leaflet_semi_implicit_tangent_kept_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_tangent_kept_resume SETUP restart_tangent_kept_first_half
  ABS 1e-10 REL 1e-6)

# The box may lie anywhere: the falling disk translated by (-1, -5) gives the untranslated
# run's numbers (falling_disk_translated.prm), serially and on 2 ranks
ifem_add_prm_test(NAME falling_disk_translated ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_translated NPROC 2 ABS 1e-10 REL 1e-6)

# --- coupled answers against independent expectations -----------------------------------
# The Stokes falling disk against the exact Stokes terminal velocity (1.00077 x Eq. 24,
# benchmarks.md section 1) by the two-run recipe of contrib/bench/falling_disk_richardson.sh
# (the FE kernel on the shipped mesh refined locally once and twice, Aitken in time,
# Richardson in the mesh size): asserted within 0.5 % (measured -0.24 %; the interface's
# first-order error is 3.3 % and 1.7 % in the two runs, so a broken coupling, kernel or
# extrapolation lands far outside the band). About 35 s on 2 cores.
ifem_add_script_test(NAME falling_disk_richardson_within LABEL coupled PROCESSORS 2
  COMMAND bash -c "WITHIN=0.5 bash ${IFEM_BENCH}/falling_disk_richardson.sh"
  EXPECT "within 0.5 % of the exact Stokes value: yes")
# The same recipe with the paper's RKPM kernel on fluid meshes that follow the disk (Mesh
# adaptation, 1 and 2 levels above the shipped 20 x 100 grid, dt = 4e-4;
# falling_disk_richardson.sh with MODE=adaptive): asserted within 0.2 % of the exact Stokes
# value (measured +0.012 %; the single runs are -9.47 % and -4.69 % off, their ratio 2.00:
# first order). About 45 s on 2 cores.
ifem_add_script_test(NAME falling_disk_adaptive_within LABEL coupled PROCESSORS 2
  COMMAND bash -c "MODE=adaptive WITHIN=0.2 bash ${IFEM_BENCH}/falling_disk_richardson.sh"
  EXPECT "within 0.2 % of the exact Stokes value: yes")
# The explicit and the semi-implicit coupling converge to each other as dt halves, at the
# first order of the explicit coupling's lag (contrib/bench/scheme_convergence.py): the
# coarse falling disk of falling_disk_short.prm to t = 0.008 at dt = 4e-4, 2e-4, 1e-4; the
# gap in the centroid's velocity (4.2e-2, 2.1e-2, 1.1e-2) halves with dt, observed order
# 0.98 (0.99 at 5e-5), asserted 1 +- 0.15.
ifem_add_script_test(NAME scheme_convergence LABEL coupled
  COMMAND ${_py} ${IFEM_BENCH}/scheme_convergence.py --ifem ${_ifem} --steps 4e-4,2e-4,1e-4
    --set "Fluid grid/Arguments=20, 50 : 0, 0 : 2, 5 : true"
    --set "Solid grid/Initial global refinements=2" --expect-order 1 --tolerance 0.15
  EXPECT "expected 1.0 \\+- 0.15: yes")
# The same with the solid coupled at its Gauss points (Coupling/Points = quadrature, the
# semi-implicit coupling by GMRES on its exact operator): the gap (4.48e-2, 2.28e-2,
# 1.16e-2) halves with dt, observed order 0.98, asserted 1 +- 0.15.
ifem_add_script_test(NAME scheme_convergence_quadrature LABEL coupled
  COMMAND ${_py} ${IFEM_BENCH}/scheme_convergence.py --ifem ${_ifem} --steps 4e-4,2e-4,1e-4
    --set "Fluid grid/Arguments=20, 50 : 0, 0 : 2, 5 : true"
    --set "Solid grid/Initial global refinements=2" --set "Coupling/Points=quadrature"
    --set "IFEM/Semi-implicit solver=gmres" --expect-order 1 --tolerance 0.15
  EXPECT "expected 1.0 \\+- 0.15: yes")
# A free, neutrally buoyant disk at the centre of a plane Couette flow translates with the
# fluid (its centre at rest, to round-off) and rotates at half the shear rate (creeping-flow
# theory, benchmarks.md section 7), each rim point within 1 % (couette_disk_rotation.prm says
# why the band; measured within 0.04 %)
ifem_add_script_test(NAME couette_disk_rotation LABEL coupled
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/couette_disk_rotation.py ${_ifem}
    ${CMAKE_CURRENT_SOURCE_DIR}/couette_disk_rotation.prm
  EXPECT "creeping-flow theory: yes")

# After an impulsive start (the leaflet's inflow switched on at t = 0) the explicit and the
# semi-implicit coupling agree as dt -> 0 (impulsive_start_agreement.py: the coarse leaflet
# to t = 0.004, explicit dt = 5e-6, semi-implicit 2.5e-5): the tip's u_y within 0.1 %
# (measured 0.053 %), u_x within 3 % (1.8 %); before the fix of doc/fluid.md 1.2 % and 47 %.
ifem_add_script_test(NAME impulsive_start_agreement LABEL coupled
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/impulsive_start_agreement.py ${_ifem}
    ${CMAKE_CURRENT_SOURCE_DIR}/leaflet_impulsive_start.prm
  EXPECT "agree: yes")

# The fluid mesh following a solid (issue 17): a disk carried down by 20 shifts, the mesh
# refined around it and coarsened behind, the fluid's state exact across the regrids, the
# identities of a step on the adapted mesh (solid_following_refinement.cc)
ifem_add_unit_test(NAME solid_following_refinement ABS 1e-12 REL 1e-6 DEBUG)
ifem_add_unit_test(NAME solid_following_refinement NPROC 2 ABS 1e-12 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_adaptive_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_semi_implicit_adaptive_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_semi_implicit_adaptive_short NPROC 2 ABS 1e-10 REL 1e-6)
# A restart on an adapted mesh: the checkpoint of step 30 (after a regrid) resumed to the
# end of falling_disk_adaptive_short.prm; its lines are the uninterrupted run's (the CSV
# series of the two runs are equal to the last bit except v_x, which is round-off, 1e-16),
# on one rank and on two
ifem_add_prm_test(NAME restart_adaptive_resume SETUP restart_adaptive_first_half ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME restart_adaptive_resume SETUP restart_adaptive_first_half NPROC 2 ABS 1e-10 REL 1e-6)
# The same after three regrids with coarsening (checkpoint at step 100), where the rebuilt
# mesh numbers its DoFs differently: the fluid's vectors go by cell; step 120 equals the
# uninterrupted run's (1 and 2 ranks)
ifem_add_prm_test(NAME restart_adaptive_regrids_resume SETUP restart_adaptive_regrids_first_half ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME restart_adaptive_regrids_resume SETUP restart_adaptive_regrids_first_half NPROC 2 ABS 1e-10 REL 1e-6)
# Quadrature coupling points (Coupling/Points = quadrature): the map between the solid's
# nodes and its cells' Gauss points (weights, positions, a linear field both ways, the
# transpose, the momentum) and through the coupling on a fluid mesh (a linear velocity
# reproduced at the nodes, the power identity); round-off printed with 1 digit (ABS 1e-12)
ifem_add_unit_test(NAME coupling_points ABS 1e-12 REL 1e-6 DEBUG)
ifem_add_unit_test(NAME coupling_points NPROC 2 ABS 1e-12 REL 1e-6)
ifem_add_prm_test(NAME falling_disk_quadrature_short ABS 1e-10 REL 1e-6 DEBUG)
ifem_add_prm_test(NAME falling_disk_quadrature_short NPROC 2 ABS 1e-10 REL 1e-6)
# The shipped verification scene prm/falling_disk_stokes.prm as it is (RKPM, the fluid mesh
# following the disk 2 levels finer, Gauss coupling points at density 1 on the disk's 320
# cells, to t = 0.09 at dt = 4e-4): its terminal velocity (falling_disk_terminal.py, Aitken
# on t = 0.03, 0.06, 0.09) within 1 % of Eq. 24, the issue's goal for one run (measured
# -0.41 %, about 57 s; with nodes on the same mesh -4.7 %, on the uniform mesh -16.0 %:
# doc/ifem.md)
ifem_add_script_test(NAME falling_disk_stokes_within LABEL coupled
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/falling_disk_stokes.prm --set Output/Directory=out --set Output/Interval=0 > run.log && ${_py} ${IFEM_BENCH}/falling_disk_terminal.py out/solid_quantities.csv --t0 0.03 --within 1"
  EXPECT "within 1 % of Eq. 24: yes")
# The paper's disk (prm/falling_disk.prm) coupled at the Gauss points of its 80 cells on
# the fluid mesh one level finer around it, dt = 4e-4 (doc/ifem.md, "Coupling points"):
# with the nodes' lumped masses as the excess inertia the start-up guard's sign-flip
# eigenvalue is 2.22 (above the theory's limit 1) and the run, let go, stops unstable after
# 12 steps (t = 0.0048: the CFL number doubles in the next step, exit status 2); with the
# points' own inertia (Inertia mass = automatic) the eigenvalue is 0.977 and the 25 steps
# run (falling_disk_inertia_mass_stability.sh). The guard's prediction checked both ways by
# the runs themselves; the eigenvalues are regression values.
ifem_add_script_test(NAME falling_disk_inertia_mass_stability LABEL coupled
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/falling_disk_inertia_mass_stability.sh ${CMAKE_SOURCE_DIR}/prm/falling_disk.prm
  EXPECT "lumped: exit status 2, lambda = 2\\.22, last time 0\\.00[0-9]+\n" "consistent: exit status 0, lambda = 0\\.977, last time 0\\.01\n")
# The paper's disk converged in one run (prm/falling_disk_adaptive.prm: the fluid mesh two
# levels finer around the disk, Gauss points on its 320 cells, dt = 4e-4) to t = 0.28, past
# its peak: the peak downward velocity (falling_disk_peak.py) within 0.5 % of 14.41 cm/s,
# the middle of the extrapolations of an independent sequence, with the nodes as coupling
# points and the disk refined with the fluid (A2-A4: Aitken 14.389, Richardson of A3 and A4
# 14.429; doc/ifem.md, "Mesh adaptation"). Measured 14.366 (-0.31 %); the shipped uniform
# scene is 12.303 (-14.6 %). About 45 s.
ifem_add_script_test(NAME falling_disk_adaptive_peak LABEL coupled
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/falling_disk_adaptive.prm --set Output/Directory=out --set Output/Interval=0 --set 'Time/End time=0.28' > run.log && ${_py} ${IFEM_BENCH}/falling_disk_peak.py out/solid_quantities.csv --within 0.5"
  EXPECT "within 0.5 % of the converged peak: yes")
# The rigid limit of the force on an immersed body (doc/ifem.md, "Forces on an immersed
# body"): DFG 2D-1's cylinder as an immersed, tethered disk (prm/dfg_2d1_immersed.prm),
# Mesh adaptation/Levels = 1 and 2 to t = 3; their first-order Richardson value of cD within
# 1 % of the body-fitted benchmark's 5.5795 (measured -0.2 %; the runs alone +17.4 % and
# +8.6 %, an error ratio of 2.0; about 160 s)
ifem_add_script_test(NAME dfg_immersed_within LABEL coupled
  COMMAND bash -c "${_py} ${IFEM_BENCH}/dfg_immersed.py --ifem ${_ifem} --out out --within 1"
  EXPECT "within 1 % of DFG 2D-1: yes")
# Turek-Hron FSI1 (prm/turek_hron_fsi1.prm) a level coarser around the flag (Mesh
# adaptation/Levels = 1: cells of 0.0125, the flag 1.6 cells thick), to t = 4: the drag of
# the cylinder and the flag within 10 % of the benchmark's 14.295. This mesh's error is the
# interface's first-order one: +8.5 % at t = 4 and +8.7 % at t = 10 and 30, against +3.3 %
# and +1.6 % one and two levels finer (doc/turek_hron.md), so the band is that error and a
# margin; a body force without the flag's share (the cylinder alone: 11.08 at t = 4, -22 %)
# or a wrong inflow lands outside it (the clamp's stiffness does not: 0.3 % from omega = 3e3
# to 1e5). u_y(A) and the lift are printed, not asserted: on this mesh they creep and have
# not settled by t = 30. About 2-3 min.
ifem_add_script_test(NAME turek_hron_fsi1_coarse_within LABEL coupled
  COMMAND bash -c "OUT=out WITHIN_DRAG=10 bash ${IFEM_BENCH}/turek_hron.sh fsi1 --set 'Mesh adaptation/Levels=1' --set 'Time/End time=4'"
  EXPECT "drag within 10 % of the benchmark: yes")
# A short Turek-Hron FSI2 start (prm/turek_hron_fsi2.prm as shipped: the flag ten times
# the fluid's density, semi-implicit, to t = 0.01): the coupling's GMRES path and its exact
# capacitance path agree to 1e-6 relative (measured 1e-9 to 7e-8: the GMRES tolerance), so
# the heavy solid's inertia term is the same in both. About 30 s.
ifem_add_script_test(NAME turek_hron_fsi2_start LABEL coupled
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/solver_paths_agree.py ${_ifem}
    ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi2.prm 0.01
  EXPECT "agree: yes")
# 3D (issue 21): the settling sphere of prm/settling_sphere_stokes.prm at the first level
# of its sequence, 20 steps from rest: the power and momentum identities at round-off,
# the volume conserved, on 1 and 2 ranks (the 2-rank output is the 1-rank one)
ifem_add_prm_test(NAME settling_sphere_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME settling_sphere_short NPROC 2 ABS 1e-10 REL 1e-6)
# ... and its first 10 steps with the iterative solver: the output of the direct solver
# (the velocity to 5 digits, REL 1e-6; the round-off y, z and identity lines, ABS 1e-10)
ifem_add_prm_test(NAME settling_sphere_fgmres ABS 1e-10 REL 1e-6)
# ten Cate's E1 (prm/ten_cate_e1.prm), 20 steps of its first level with IMEX convection:
# the identities at round-off (ABS 1e-10); the velocity history, regression values (REL 1e-6)
ifem_add_prm_test(NAME ten_cate_e1_start ABS 1e-10 REL 1e-6)
