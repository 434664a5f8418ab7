# The bench scripts of contrib/bench/ on tiny inputs (label bench).
# (The functions are defined in ../CMakeLists.txt.)

# the references: Eq. 24 and the exact Stokes value of benchmarks.md, section 1
ifem_add_bench_test(NAME falling_disk_reference
  COMMAND ${_py} ${IFEM_BENCH}/falling_disk_reference.py
  EXPECT "eq24 1\\.75234" "exact 1\\.75369")
ifem_add_bench_test(NAME coupling_cost
  COMMAND bash ${IFEM_BENCH}/coupling_cost.sh fe 1000 ""
  EXPECT "fe +[0-9]+ +1000 +[0-9]+")
ifem_add_bench_test(NAME csm1
  COMMAND bash ${IFEM_BENCH}/csm1.sh 0 1
  EXPECT "level +DoFs" "0 +[0-9]+ +-[0-9.e-]+ +[0-9.e-]+ +-[0-9.e-]+")
ifem_add_bench_test(NAME dfg_2d1
  COMMAND bash ${IFEM_BENCH}/dfg_2d1.sh 0
  EXPECT "0 +[0-9]+ +5\\.[0-9]+ +[0-9.e+-]+ +[0-9.]+ ")
ifem_add_bench_test(NAME imex_step_cost
  COMMAND bash ${IFEM_BENCH}/imex_step_cost.sh 0 20
  EXPECT "0 +[0-9]+ +[0-9.]+ ")
# csm3.py on a short coarse run of its scene (three swings); dfg_2d2.py on a synthetic
# series with a known answer (tests/bench/inputs/dfg_2d2_synthetic.py: St = 0.3, cL,max = 1,
# cD,max = 3.24), since the shedding takes too long to develop for a smoke test
ifem_add_bench_test(NAME csm3
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/csm3.prm --no-timing --set 'Solid/Degree=1' --set 'Time/End time=3.5' --set 'Time/Time step=0.01' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log && ${_py} ${IFEM_BENCH}/csm3.py run/solid_points.csv"
  EXPECT "u_y" "[Ff]requency")
ifem_add_bench_test(NAME dfg_2d2
  COMMAND bash -c "${_py} ${CMAKE_CURRENT_SOURCE_DIR}/inputs/dfg_2d2_synthetic.py > series.csv && ${_py} ${IFEM_BENCH}/dfg_2d2.py series.csv 1"
  EXPECT "cD,max = 3\\.2400" "cL,max = 1\\.0000" "St     = 0\\.3000")
# the falling-disk scripts on a coarse Stokes disk over a few steps
set(_coarse_disk "--set 'Fluid grid/Arguments=10, 25 : 0, 0 : 2, 5 : true' --set 'Solid grid/Initial global refinements=2'")
ifem_add_bench_test(NAME falling_disk_richardson
  COMMAND bash -c "END_TIME=0.012 T0=0.004 SETS=\"--set 'Fluid grid/Arguments=10, 25 : 0, 0 : 2, 5 : true'\" bash ${IFEM_BENCH}/falling_disk_richardson.sh"
  EXPECT "level 1: v_t = [0-9.]+" "level 2: v_t = [0-9.]+" "Richardson 2 v2 - v1 = [0-9.]+ .*against the exact Stokes value \\(1\\.75369")
ifem_add_bench_test(NAME falling_disk_study
  COMMAND bash -c "printf '%s\\n' \"coarse rkpm | ${_coarse_disk} --set Time/End\\ time=0.012 --set Time/Time\\ step=2e-4\" > cases && T0=0.004 bash ${IFEM_BENCH}/falling_disk_study.sh cases"
  EXPECT "coarse rkpm +[0-9]+ +[0-9]+ +[0-9.]+ +[-+0-9.]+%")
ifem_add_bench_test(NAME falling_disk_figures
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/falling_disk_stokes_uniform.prm --no-timing ${_coarse_disk} --set 'Time/End time=0.004' --set 'Time/Time step=2e-4' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log && ${_py} ${IFEM_BENCH}/falling_disk_figures.py velocity velocity.png 10 coarse=run/solid_quantities.csv && test -s velocity.png && echo figure written"
  EXPECT "figure written")
# the leaflet's scripts on a few semi-implicit steps; tip_difference.py compares the run
# with itself (difference exactly 0)
set(_leaflet_run "${_ifem} ${CMAKE_SOURCE_DIR}/prm/leaflet.prm --no-timing --set 'Time/End time=0.01' --set 'Output/Directory=run' --set 'Output/Interval=0' > run.log")
ifem_add_bench_test(NAME leaflet_figures
  COMMAND bash -c "${_leaflet_run} && ${_py} ${IFEM_BENCH}/leaflet_figures.py tip.png run=run/solid_quantities.csv && test -s tip.png && echo figure written"
  EXPECT "max \\|u\\|" "figure written")
ifem_add_bench_test(NAME tip_difference
  COMMAND bash -c "${_leaflet_run} && ${_py} ${IFEM_BENCH}/tip_difference.py run/solid_quantities.csv run/solid_quantities.csv"
  EXPECT "run/solid_quantities.csv +[0-9.e+-]+ +0\\.00%")
ifem_add_bench_test(NAME openifem_leaflet_study
  COMMAND bash -c "echo 'short | --set Time/End\\ time=0.02' > cases && bash ${IFEM_BENCH}/openifem_leaflet_study.sh cases"
  EXPECT "short +[0-9]+ +[0-9]+ +[-0-9.e]+ +[-0-9.e]+")
ifem_add_bench_test(NAME stability_study
  COMMAND bash -c "JOBS=1 bash ${IFEM_BENCH}/stability_study.sh smoke"
  EXPECT "== smoke")
ifem_add_bench_test(NAME sign_flip_check
  COMMAND ${_py} ${IFEM_BENCH}/sign_flip_check.py --ifem ${_ifem} --only "cavity BE rho_s 2.5 ref 3 fluid 8"
  EXPECT "1 of 1 cases sorted right")
# the semi-implicit step's cost against the explicit one's, 30 steps each (issue 18's
# measure; the ratio is printed, not asserted: timings are the machine's)
ifem_add_bench_test(NAME semi_implicit_cost
  COMMAND bash ${IFEM_BENCH}/semi_implicit_cost.sh --short
  EXPECT "semi-implicit / explicit per step [0-9.]+ \\([0-9.]+ ms / [0-9.]+ ms\\)")
# Turek-Hron: the driver and its analysis on a coarse FSI1 start (the fluid a level coarser
# around the flag, to t = 0.5)
ifem_add_bench_test(NAME turek_hron
  COMMAND bash ${IFEM_BENCH}/turek_hron.sh fsi1 --coarse
  EXPECT "FSI1 at t = 0\\.5" "FSI1 u_y\\(A\\) error [-+0-9.]+ % , drag error [-+0-9.]+ % , wall [0-9]+ s")
# turek_hron.py's periodic analysis (FSI2/FSI3) on a synthetic series with a known answer
# (tests/bench/inputs/turek_hron_synthetic.py: the 2006 FSI2 means and amplitudes, u_y and
# lift at 1.9 Hz, u_x and drag at 3.8 Hz, spikes of +-6 N on the forces): the amplitudes
# within 0.5 % of the 2006 values, the frequencies to 0.01 % (-5 % from u_y's 2.0)
ifem_add_bench_test(NAME turek_hron_periodic
  COMMAND bash -c "${_py} ${CMAKE_CURRENT_SOURCE_DIR}/inputs/turek_hron_synthetic.py && ${_py} ${IFEM_BENCH}/turek_hron.py fsi2 ."
  EXPECT "u_x +-14\\.58 .*\\[ 3\\.800\\] +2006: amplitude +[-+]0\\.[0-4][0-9] %, frequency +[-+]0\\.00 %"
         "u_y +1\\.23 .*\\[ 1\\.900\\] +2006: amplitude +[-+]0\\.[0-4][0-9] %, frequency +-5\\.00 %"
         "drag +208\\.8 .*\\[ 3\\.800\\] +2006: amplitude +[-+]0\\.[0-4][0-9] %, frequency +[-+]0\\.00 %"
         "lift .*\\[ 1\\.900\\] +2006: amplitude +[-+]0\\.[0-4][0-9] %, frequency +-5\\.00 %")
# the settling sphere (issue 21): Haberman and Sayre's formula against their exact values
# (benchmarks.md, section 7: within 0.1 % up to lambda = 0.3, where settling_sphere.py
# uses it); the first level of the scene's sequence (settling_sphere.sh --coarse: the fluid
# one level finer around the sphere, 36260 DoFs, the solid Q2 on 7 cells; about 35 s)
# against the formula within the error that mesh has: measured -3.74 %, of which -2.67 %
# is the 7-cell ball's volume (doc/three_d.md; levels 2 and 3 give +1.51 % and +1.36 %),
# asserted within 5 %
ifem_add_bench_test(NAME settling_sphere_reference
  COMMAND ${_py} ${IFEM_BENCH}/settling_sphere.py --table
  EXPECT "lambda 0\\.1: formula 0\\.7916, exact 0\\.792, difference [-+]0\\.0[0-9]%"
         "lambda 0\\.2: formula 0\\.5953, exact 0\\.595, difference [-+]0\\.0[0-9]%"
         "lambda 0\\.3: formula 0\\.4220, exact 0\\.422, difference [-+]0\\.0[0-9]%")
ifem_add_bench_test(NAME settling_sphere
  COMMAND bash -c "WITHIN=5 bash ${IFEM_BENCH}/settling_sphere.sh --coarse"
  EXPECT "sphere lambda 0\\.2, U_ref 0\\.00132297, U [0-9.e-]+ \\(extrapolated\\), error [-+0-9.]+ % , wall [0-9]+ s"
         "within 5 %: yes")
# ten Cate's sphere (issue 21): the Basset-Boussinesq-Oseen integrator ten_cate.py compares
# a run's early velocities with, against exact solutions: the exponential without the
# history term (first order, 4000 steps: within 1e-3), the early-time expansion with it
# (t = 1e-6: within 5e-4, the history term 5.3e-3) and its step convergence
ifem_add_bench_test(NAME ten_cate_bbo
  COMMAND ${_py} ${IFEM_BENCH}/ten_cate.py --check
  EXPECT "check: yes")
# The slice picture's reader (slice_figure.py, issue 21): one step of the settling sphere's
# first level written as VTU, decoded from deal.II's compressed binary format and sliced at
# z = 0. Against the scene's geometry: the fluid points fill the cylinder of radius 0.5 and
# half-length 2.25 (subdivided_cylinder 18 : 0.5 : 2.25), and the plane holds points.
ifem_add_bench_test(NAME slice_figure
  COMMAND bash -c "${_ifem} ${CMAKE_SOURCE_DIR}/prm/settling_sphere_stokes.prm --no-timing --set 'Mesh adaptation/Levels=1' --set 'Solid grid/Initial global refinements=0' --set 'Time/End time=2.5e-4' --set Output/Interval=1 --set Output/Directory=out > run.log && ${_py} ${IFEM_BENCH}/slice_figure.py out/fluid_0001.pvtu slice.png --solid out/solid_0001.pvtu --window -0.6 0.6 -0.5 0.5"
  EXPECT "box x -2\\.25 \\.\\.\\. 2\\.25, y -0\\.5 \\.\\.\\. 0\\.5, z -0\\.5 \\.\\.\\. 0\\.5, max distance from the x axis 0\\.5"
         "slice\\.png: [0-9]+ points in the plane")
