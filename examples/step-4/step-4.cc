/* ifem tutorial step-4: the IFEM time loop of the paper's Eqs. 23a-f written out, on a
 * disk falling through a viscous fluid in creeping flow, its terminal velocity against the
 * wall-corrected Stokes formula (Eq. 24), and the error against the run time.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-4 [step-4.prm] [--timing]`.
 */

// @sect3{Include files}
//
// The three modules of the library this step puts together, each met in an earlier step:
// the fluid (step-1), the solid (step-2) and the coupling (step-3). The `ifem` scene runner
// does what this program does, through the class IFEMSolver, and more (the start-up
// report with the stability guard, semi-implicit coupling, mesh adaptation, output,
// checkpoints); here the loop is spelled out, one line per equation of the paper.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace Step4
{
  using namespace dealii;

  // @sect3{The parameters}
  //
  // The library's parameter structures in the subsections the `ifem` scene runner reads
  // (step-4.prm is prm/falling_disk_stokes_uniform.prm with the time step of
  // prm/falling_disk_stokes.prm), the time step and the end time, and the study: which
  // kernels, on which levels of uniform refinement. A level refines the fluid and the
  // solid together, so that the solid's node spacing keeps its ratio to the fluid's.
  struct Parameters
  {
    Parameters()
      : fluid_grid("Fluid grid",
                   "subdivided_hyper_rectangle",
                   "20, 100 : 0, 0 : 2, 5 : true",
                   0)
      , solid_grid("Solid grid", "hyper_ball", "1, 3 : 0.25 : false", 3)
    {
    }

    void
    add_parameters(ParameterHandler &prm)
    {
      fluid_grid.add_parameters(prm);
      fluid.add_parameters(prm);
      boundary_conditions.add_parameters(prm);
      solid_grid.add_parameters(prm);
      material.add_parameters(prm);
      solid.add_parameters(prm);
      coupling.add_parameters(prm);
      prm.enter_subsection("Time");
      prm.add_parameter("Time step", time_step, "The time step dt.", Patterns::Double(0));
      prm.add_parameter("End time",
                        end_time,
                        "The run ends here; the terminal velocity is extrapolated from the "
                        "velocities at a third, two thirds and all of it (a number of steps "
                        "divisible by three).",
                        Patterns::Double(0));
      prm.leave_subsection();
      prm.enter_subsection("Convergence study");
      prm.add_parameter("Kernels",
                        kernels,
                        "The delta functions to couple with, one run each per level "
                        "(rkpm, fe; peskin needs square fluid cells).");
      prm.add_parameter("Levels",
                        levels,
                        "The global refinements of both the fluid grid and the solid grid "
                        "to run on, coarsest first.");
      prm.leave_subsection();
    }

    ifem::GridDescription                    fluid_grid;
    ifem::fluid::FluidParameters             fluid;
    ifem::fluid::BoundaryConditionParameters boundary_conditions;
    ifem::GridDescription                    solid_grid;
    ifem::solid::MaterialParameters          material;
    ifem::solid::SolidParameters             solid;
    ifem::coupling::CouplingParameters       coupling;
    double                                   time_step = 4e-4;
    double                                   end_time  = 0.15;
    std::vector<std::string>                 kernels   = {"rkpm", "fe"};
    std::vector<unsigned int>                levels    = {0};
  };

  // @sect3{The reference: Eq. 24}
  //
  // A disk of radius r settling midway between two parallel walls a distance 2L apart in
  // creeping flow reaches (Faxen's wall correction, the paper's Eq. 24)
  //
  //   u_t = (rho_s - rho) g r^2 / (4 mu) (ln(L/r) - 0.9157 + 1.7244 (r/L)^2
  //                                       - 1.7302 (r/L)^4).
  //
  // The program takes r from the solid's mesh (the largest distance of a node from the
  // centroid of the nodes: the disk's boundary nodes lie on its circle) and L from the
  // fluid's box (half its width), so that the reference follows the parameter file.
  double
  eq24(const double rho_s,
       const double rho,
       const double g,
       const double r,
       const double mu,
       const double L)
  {
    const double q = r / L;
    return (rho_s - rho) * g * r * r / (4 * mu) *
           (std::log(L / r) - 0.9157 + 1.7244 * q * q - 1.7302 * q * q * q * q);
  }

  // @sect3{What a run gives}
  //
  // The velocity history (for the picture), the three samples and their extrapolation.
  struct Run
  {
    std::string         kernel;
    unsigned int        level = 0;
    std::vector<double> times, velocities;
    double              terminal_velocity = 0;
    double              wall_time         = 0;
  };

  // @sect3{The FallingDisk class}
  //
  // One object runs the study: for each kernel and level a fresh fluid, solid and
  // coupling, the time loop, and a line of the table.
  class FallingDisk
  {
  public:
    FallingDisk(const Parameters &parameters, const bool print_timing);

    void
    run();

  private:
    Run
    run_one(const std::string &kernel, const unsigned int level);

    void
    write_picture(const std::vector<Run> &runs, const double reference) const;

    const Parameters  &parameters;
    const bool         print_timing;
    MPI_Comm           communicator;
    ConditionalOStream pcout;
    TimerOutput        timer;
    double             reference = 0;
  };



  FallingDisk::FallingDisk(const Parameters &parameters, const bool print_timing)
    : parameters(parameters)
    , print_timing(print_timing)
    , communicator(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
  {
  }



  // @sect4{Positions and forces of the solid's points}
  //
  // The solid's nodes are the coupling's points, in the order of the node numbers: point n
  // is at the current position X_n + u_n, and its values (force, velocity) are the DoFs
  // node_dofs(n) of the solid's nodal vectors.
  std::vector<Point<2>>
  current_points(const ifem::solid::LagrangianSolid<2> &solid)
  {
    std::vector<Point<2>> points(solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      points[n] = solid.current_node(n);
    return points;
  }

  void
  nodal_to_points(const ifem::solid::LagrangianSolid<2> &solid,
                  const Vector<double>                  &nodal,
                  Vector<double>                        &at_points)
  {
    at_points.reinit(2 * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < 2; ++c)
        at_points[2 * n + c] = nodal[solid.node_dofs(n)[c]];
  }

  void
  points_to_nodal(const ifem::solid::LagrangianSolid<2> &solid,
                  const Vector<double>                  &at_points,
                  Vector<double>                        &nodal)
  {
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < 2; ++c)
        nodal[solid.node_dofs(n)[c]] = at_points[2 * n + c];
  }



  // @sect4{FallingDisk::run_one}
  //
  // One run of the IFEM method. The set-up first: the fluid on the refined box (no slip on
  // its four walls, at rest), the solid on its own refined mesh (at rest at its reference
  // position), and the coupling between them with the kernel of this run.
  Run
  FallingDisk::run_one(const std::string &kernel, const unsigned int level)
  {
    Timer wall_clock;
    Run   result;
    result.kernel = kernel;
    result.level  = level;

    parallel::distributed::Triangulation<2> triangulation(communicator);
    ifem::GridDescription                   fluid_grid = parameters.fluid_grid;
    fluid_grid.initial_refinements += level;
    fluid_grid.create(triangulation);
    ifem::fluid::BoundaryConditions<2> boundary_conditions(parameters.boundary_conditions);
    ifem::fluid::NavierStokes<2>       fluid(triangulation,
                                       parameters.fluid,
                                       boundary_conditions,
                                       timer);
    fluid.setup();

    ifem::GridDescription solid_grid = parameters.solid_grid;
    solid_grid.initial_refinements += level;
    ifem::solid::LagrangianSolid<2> solid(solid_grid,
                                          parameters.material,
                                          parameters.solid.degree,
                                          communicator);

    ifem::coupling::CouplingParameters coupling_parameters = parameters.coupling;
    coupling_parameters.kernel                             = kernel;
    ifem::coupling::CouplingOperator<2> coupling(
      fluid.get_dof_handler(),
      fluid.get_mapping(),
      ifem::coupling::create_kernel<2>(coupling_parameters, fluid.get_fe().base_element(0)));
    coupling.reinit(current_points(solid));

    // Eq. 24 for this scene, once.
    if (reference == 0)
      {
        Point<2> centre;
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          centre += solid.reference_node(n) / solid.n_nodes();
        double r = 0;
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          r = std::max(r, solid.reference_node(n).distance(centre));
        const auto box = GridTools::compute_bounding_box(triangulation);
        const auto g   = parameters.solid.gravity;
        AssertThrow(g.size() == 2, ExcMessage("Solid/Gravity: the disk falls under gravity"));
        reference =
          eq24(solid.density(),
               parameters.fluid.density,
               std::abs(g[1]),
               r,
               parameters.fluid.viscosity,
               (box.get_boundary_points().second[0] - box.get_boundary_points().first[0]) / 2);
      }

    const double       dt      = parameters.time_step;
    const unsigned int n_steps = std::lround(parameters.end_time / dt);
    IFEM_CHECK_INPUT(n_steps >= 3 && n_steps % 3 == 0 &&
                       std::abs(n_steps * dt - parameters.end_time) < 1e-9 * dt,
                     "Time/End time: must be a multiple of three time steps (the terminal "
                     "velocity is extrapolated from a third, two thirds and all of the run)");

    pcout << kernel << ", level " << level << ": " << fluid.n_dofs() << " fluid DoFs, "
          << coupling.n_points() << " solid points, " << n_steps << " steps of dt = " << dt
          << "\n";

    // The nodal vectors of the step. The lumped masses m_I are fixed (a Lagrangian
    // quantity); the velocity starts at rest and the previous step's velocity is kept for
    // the acceleration of Eq. 23a.
    const Vector<double>          mass         = solid.lumped_mass();
    Vector<double>                old_velocity = solid.velocity;
    Vector<double>                acceleration(solid.n_dofs());
    Vector<double>                force(solid.n_dofs());
    Vector<double>                force_at_points, velocity_at_points;
    TrilinosWrappers::MPI::Vector spread_force(fluid.locally_owned_dofs_set(), communicator);
    TrilinosWrappers::MPI::Vector fluid_velocity(fluid.locally_owned_dofs_set(), communicator);

    // The disk's velocity as the mass-weighted mean of its nodes' (the centroid's).
    double total_mass = 0;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      total_mass += mass[solid.node_dofs(n)[1]];
    const auto centroid_velocity = [&]() {
      double sum = 0;
      for (unsigned int n = 0; n < solid.n_nodes(); ++n)
        sum += mass[solid.node_dofs(n)[1]] * solid.velocity[solid.node_dofs(n)[1]];
      return -sum / total_mass; // positive downwards
    };

    // (2) of the paper's outline at t = 0: the interaction force of Eq. 23a at rest,
    //
    //   F_I = -(1 - rho/rho_s) m_I (a_I - g) - int_{Omega_0} P : grad_X N_I dX,
    //
    // the disk's weight less its buoyancy, since nothing is deformed or accelerated yet.
    // (The artificial fluid's viscous stress, the -sigma_ij,j of Eq. 23a, is left out, as
    // `IFEM/Artificial fluid viscous stress` does by default; doc/ifem.md says why.)
    const auto compute_force = [&]() {
      TimerOutput::Scope scope(timer, "(23a) interaction force");
      solid.interaction_force(solid.displacement,
                              solid.velocity,
                              acceleration,
                              mass,
                              parameters.solid.gravity,
                              parameters.fluid.density,
                              0.,
                              force);
      nodal_to_points(solid, force, force_at_points);
    };
    compute_force();

    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        // (3) Eq. 23b: the nodal forces spread onto the fluid's velocity DoFs,
        // b_J = sum_I phi_J(x_I) F_I, with the kernel at the points' current positions.
        {
          TimerOutput::Scope scope(timer, "(23b) spread");
          spread_force = 0;
          coupling.spread(force_at_points, spread_force);
        }

        // (4) Eqs. 23c, 23d: one step of the incompressible Navier-Stokes equations with b
        // on the right-hand side of the momentum equation (BDF2 after a first backward
        // Euler step, Taylor-Hood, a direct solver: the fluid's own timer sections).
        fluid.set_nodal_force(&spread_force);
        fluid.advance(dt);

        // (5) Eq. 23e: the new fluid velocity interpolated to the solid's points,
        // v_I = sum_J phi_J(x_I) v_J, the same kernel's transpose.
        {
          TimerOutput::Scope scope(timer, "(23e) interpolate");
          fluid.copy_solution(fluid_velocity);
          coupling.interpolate(fluid_velocity, velocity_at_points);
          points_to_nodal(solid, velocity_at_points, solid.velocity);
        }

        // (6) Eq. 23f: the solid moves with that velocity, u^{n+1} = u^n + dt v^{n+1}, and
        // the coupling's particles with it (they are sorted into the fluid cells they now
        // lie in and their rows of Phi are computed anew).
        {
          TimerOutput::Scope scope(timer, "(23f) move");
          solid.displacement.add(dt, solid.velocity);
          solid.time = fluid.time();
          coupling.move(current_points(solid));
        }

        // (1)-(2) for the next step: the force at the new configuration, with the
        // acceleration a = (v^{n+1} - v^n) / dt. An element that inverts stops the run
        // here with a message naming it and the time.
        acceleration = solid.velocity;
        acceleration -= old_velocity;
        acceleration /= dt;
        old_velocity = solid.velocity;
        compute_force();

        AssertThrow(std::isfinite(centroid_velocity()),
                    ExcMessage("the disk's velocity is not finite at t = " +
                               std::to_string(fluid.time())));
        result.times.push_back(fluid.time());
        result.velocities.push_back(centroid_velocity());
        if (step % (n_steps / 3) == 0)
          {
            double y = 0;
            for (unsigned int n = 0; n < solid.n_nodes(); ++n)
              y += mass[solid.node_dofs(n)[1]] * solid.current_node(n)[1] / total_mass;
            pcout << "  t = " << std::fixed << std::setprecision(4) << fluid.time()
                  << ": centroid y = " << std::setprecision(6) << y
                  << ", velocity = " << std::setprecision(6) << centroid_velocity()
                  << std::defaultfloat << "\n";
          }
      }
    fluid.set_nodal_force(nullptr);

    // The terminal velocity. The disk's velocity approaches it as v(t) = v_inf + A q^t
    // (the flow across the channel settles on the viscous time scale); Aitken's
    // delta-squared rule on three equally spaced samples removes that transient:
    // v_inf = v2 - (v2 - v1)^2 / (v2 - 2 v1 + v0).
    const double v0          = result.velocities[n_steps / 3 - 1];
    const double v1          = result.velocities[2 * n_steps / 3 - 1];
    const double v2          = result.velocities[n_steps - 1];
    result.terminal_velocity = v2 - (v2 - v1) * (v2 - v1) / (v2 - 2 * v1 + v0);
    result.wall_time         = wall_clock.wall_time();
    pcout << "  terminal velocity " << std::setprecision(6) << result.terminal_velocity
          << ", error against Eq. 24 " << std::fixed << std::setprecision(2) << std::showpos
          << 100 * (result.terminal_velocity / reference - 1) << " %" << std::noshowpos;
    if (print_timing)
      pcout << ", wall " << std::setprecision(1) << result.wall_time << " s";
    pcout << std::defaultfloat << "\n";
    return result;
  }



  // @sect4{FallingDisk::write_picture}
  //
  // The velocity histories of all runs against Eq. 24, as SVG: time to the right, velocity
  // up, one line per run (red for RKPM, blue dashed for the FE kernel, darker the finer the
  // level), from rest at t = 0, and Eq. 24 as a green horizontal line.
  void
  FallingDisk::write_picture(const std::vector<Run> &runs, const double reference) const
  {
    if (Utilities::MPI::this_mpi_process(communicator) != 0)
      return;
    const double width = 600, height = 380, left = 60, right = 190, bottom = 50, top = 30;
    const double t_max = parameters.end_time, v_max = 1.2 * reference;
    const auto   x = [&](const double t) { return left + (width - left - right) * t / t_max; };
    const auto   y = [&](const double v) {
      return height - bottom - (height - top - bottom) * v / v_max;
    };
    std::ofstream svg("step-4-velocity.svg");
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
        << height << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<path d=\"M " << x(0) << ' ' << y(v_max) << " L " << x(0) << ' ' << y(0) << " L "
        << x(t_max) << ' ' << y(0) << "\" stroke=\"black\" fill=\"none\"/>\n";
    // the axes' ticks: the velocity's every 0.5, the time's at the three samples
    for (double v = 0; v <= v_max; v += 0.5)
      svg << "<text x=\"" << left - 40 << "\" y=\"" << y(v) + 4 << "\">" << v
          << "</text>\n<line x1=\"" << x(0) - 5 << "\" y1=\"" << y(v) << "\" x2=\"" << x(0)
          << "\" y2=\"" << y(v) << "\" stroke=\"black\"/>\n";
    for (unsigned int i = 0; i <= 3; ++i)
      svg << "<text x=\"" << x(t_max * i / 3) - 12 << "\" y=\"" << y(0) + 18 << "\">"
          << t_max * i / 3 << "</text>\n<line x1=\"" << x(t_max * i / 3) << "\" y1=\"" << y(0)
          << "\" x2=\"" << x(t_max * i / 3) << "\" y2=\"" << y(0) + 5
          << "\" stroke=\"black\"/>\n";
    svg << "<text x=\"" << x(t_max / 2) - 20 << "\" y=\"" << height - 12 << "\">t (s)</text>\n"
        << "<text x=\"" << left - 40 << "\" y=\"" << top - 10
        << "\">the disk's velocity (cm/s)</text>\n";

    // one line per run, and its legend entry on the right
    const auto legend =
      [&](const unsigned int row, const std::string &style, const std::string &label) {
        const double ly = top + 20 + 20 * row, lx = width - right + 15;
        svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 30 << "\" y2=\""
            << ly << "\" " << style << "/>\n<text x=\"" << lx + 38 << "\" y=\"" << ly + 4
            << "\">" << label << "</text>\n";
      };
    const unsigned int finest = std::max(1u, parameters.levels.back());
    for (unsigned int i = 0; i < runs.size(); ++i)
      {
        const Run        &run    = runs[i];
        const bool        fe     = run.kernel == "fe";
        const int         light  = 170 - 150 * int(run.level) / int(finest);
        const std::string colour = fe ? "rgb(" + std::to_string(light / 2) + "," +
                                          std::to_string(light / 2 + 40) + ",255)" :
                                        "rgb(255," + std::to_string(light / 2 + 40) + "," +
                                          std::to_string(light / 3) + ")";
        const std::string style = "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
                                  (fe ? " stroke-dasharray=\"7 4\"" : "");
        svg << "<polyline " << style << " points=\"" << x(0) << ',' << y(0) << ' ';
        for (unsigned int k = 0; k < run.times.size(); ++k)
          svg << x(run.times[k]) << ',' << y(run.velocities[k]) << ' ';
        svg << "\"/>\n";
        legend(i, style, run.kernel + ", level " + std::to_string(run.level));
      }
    svg << "<line x1=\"" << x(0) << "\" y1=\"" << y(reference) << "\" x2=\"" << x(t_max)
        << "\" y2=\"" << y(reference) << "\" stroke=\"#2ca02c\" stroke-width=\"1.5\"/>\n";
    legend(runs.size(), "stroke=\"#2ca02c\" stroke-width=\"1.5\"", "Eq. 24");
    svg << "</svg>\n";
  }



  // @sect4{FallingDisk::run}
  //
  // The runs, coarsest level first for each kernel, then the table: the error against
  // Eq. 24 and, for each pair of consecutive levels, the extrapolation that the error's
  // first order allows, v = 2 v_fine - v_coarse (Richardson).
  void
  FallingDisk::run()
  {
    pcout << "The falling disk in creeping flow: its terminal velocity against Eq. 24\n";
    std::vector<Run> runs;
    for (const std::string &kernel : parameters.kernels)
      for (const unsigned int level : parameters.levels)
        runs.push_back(run_one(kernel, level));
    pcout << "Eq. 24: " << std::setprecision(6) << reference << " cm/s\n"
          << "kernel level  terminal v   error %" << (print_timing ? "   wall s" : "") << "\n";
    for (unsigned int i = 0; i < runs.size(); ++i)
      {
        const Run &run = runs[i];
        pcout << std::setw(6) << run.kernel << std::setw(6) << run.level << std::fixed
              << std::setprecision(5) << std::setw(12) << run.terminal_velocity << std::showpos
              << std::setprecision(2) << std::setw(10)
              << 100 * (run.terminal_velocity / reference - 1) << std::noshowpos;
        if (print_timing)
          pcout << std::setprecision(1) << std::setw(9) << run.wall_time;
        pcout << std::defaultfloat << "\n";
        if (i > 0 && runs[i - 1].kernel == run.kernel && run.level == runs[i - 1].level + 1)
          {
            const double v = 2 * run.terminal_velocity - runs[i - 1].terminal_velocity;
            pcout << std::setw(6) << run.kernel << std::setw(2) << runs[i - 1].level << "+"
                  << std::setw(3) << run.level << std::fixed << std::setprecision(5)
                  << std::setw(12) << v << std::showpos << std::setprecision(2) << std::setw(10)
                  << 100 * (v / reference - 1) << std::noshowpos << "  (Richardson)";
            if (print_timing)
              pcout << std::setprecision(1) << std::setw(9)
                    << runs[i - 1].wall_time + run.wall_time;
            pcout << std::defaultfloat << "\n";
          }
      }
    write_picture(runs, reference);
    if (print_timing)
      timer.print_summary();
  }
} // namespace Step4



// @sect3{The main function}
//
// As in the earlier steps: the parameters declared, read (step-4.prm by default) and
// checked, then the study.
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

      std::string prm_file     = "step-4.prm";
      bool        print_timing = false;
      for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--timing")
          print_timing = true;
        else
          prm_file = argv[i];

      Step4::Parameters parameters;
      ParameterHandler  prm;
      parameters.add_parameters(prm);
      prm.parse_input(prm_file);
      parameters.fluid.check();
      parameters.material.check();
      parameters.solid.check(2);

      Step4::FallingDisk study(parameters, print_timing);
      study.run();
    }
  catch (std::exception &exc)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "Exception: " << exc.what() << "\n"
                << "----------------------------------------------------" << std::endl;
      return 1;
    }
  catch (...)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "Unknown exception!\n"
                << "----------------------------------------------------" << std::endl;
      return 1;
    }
  return 0;
}
