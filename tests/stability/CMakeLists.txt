# Stability on stiff and extreme cases and the explicit coupling's start-up guard.
# (The functions are defined in ../CMakeLists.txt.)

# Stability on stiff and extreme cases (issue 7): the study's cavity scene at its default
# step, and the explicit excess-inertia instability above the density threshold stopping
# cleanly. The stopped run's figures (velocity, J) come from an instability that grows by
# a factor ~ 4 per step (alternating in sign) for 13 steps: round-off of ~ 1e-12 in the
# first fluid solves (it depends on the BLAS) is amplified ~ 7e7 times, so they are
# compared to 1e-4; the step and the exit status are asserted exactly.
ifem_add_prm_test(NAME stability_cavity_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_cavity_heavy_stops EXIT 2 ABS 1e-10 REL 1e-4)
# the explicit coupling's start-up guard (doc/stability.md): a sign-flip eigenvalue above
# 1 is refused, naming the time step (elasticity) or the density (excess inertia); the
# solver chooses dt from the elastic formula
ifem_add_prm_test(NAME stability_time_step_above_bound EXIT 1)
ifem_add_prm_test(NAME stability_excess_density_refused EXIT 1)
ifem_add_prm_test(NAME stability_time_step_from_bound ABS 1e-10 REL 1e-6)
# extreme cases (doc/stability.md): each runs or stops with a message, never with NaN
ifem_add_prm_test(NAME stability_thin_leaflet_coarse_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_soft_disk_inverts_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_lid_stops EXIT 2 ABS 1e-10 REL 1e-4)
ifem_add_prm_test(NAME stability_disk_at_wall_short ABS 1e-10 REL 1e-6)
ifem_add_prm_test(NAME stability_re1000_short ABS 1e-10 REL 1e-6)
