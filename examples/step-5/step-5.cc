/* ifem tutorial step-5: stiff and heavy solids. The explicit coupling of step-4 is stable
 * only below a time step that shrinks with the solid's stiffness, and at no time step when
 * the solid is much denser than the fluid; the semi-implicit coupling takes the fluid's own
 * time step. Shown on OpenIFEM's leaflet scene.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-5 [step-5.prm] [--timing]`.
 */

// @sect3{Include files}
//
// Besides the modules of steps 1-4, the `ifem` module: IFEMSolver, the time loop that
// step-4 wrote out (with the semi-implicit coupling as its other scheme), and the two
// estimates of the explicit coupling's stability that the `ifem` runner's start-up report
// prints (ExplicitCouplingBound, SignFlipEigenvalue).
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/fluid_setup.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/coupling_report.h>
#include <ifem/ifem/explicit_coupling_bound.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/sign_flip_eigenvalue.h>
#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace Step5
{
  using namespace dealii;

  // @sect3{The parameters}
  //
  // The scene in the subsections the `ifem` runner reads (step-5.prm is
  // prm/openifem_leaflet.prm without its output), and the study of the explicit coupling:
  // its runs (the solid's density, the time step as a multiple of the elastic bound, the
  // fluid's time scheme) and their length.
  struct Parameters
  {
    Parameters()
      : fluid_grid("Fluid grid", "subdivided_hyper_rectangle", "80, 20 : 0, 0 : 4, 1 : true", 0)
      , solid_grid("Solid grid",
                   "subdivided_hyper_rectangle",
                   "2, 8 : 0.95, 0.001 : 1.05, 0.4 : true",
                   2)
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
      ifem.add_parameters(prm);
      prm.enter_subsection("Time");
      prm.add_parameter("Time step",
                        time_step,
                        "The semi-implicit run's time step.",
                        Patterns::Double(0));
      prm.add_parameter("End time",
                        end_time,
                        "The semi-implicit run's end.",
                        Patterns::Double(0));
      prm.leave_subsection();
      prm.enter_subsection("Explicit coupling study");
      prm.add_parameter(
        "Runs",
        runs,
        "The explicit runs, '|'-separated, each 'rho_s, factor, time scheme': the solid's "
        "density, the time step as a multiple of the elastic bound, and the fluid's time "
        "scheme (backward euler or bdf2).");
      prm.add_parameter("Steps",
                        steps,
                        "An explicit run that lasts this many steps counts as stable.",
                        Patterns::Integer(1));
      prm.leave_subsection();
    }

    ifem::GridDescription                    fluid_grid;
    ifem::fluid::FluidParameters             fluid;
    ifem::fluid::BoundaryConditionParameters boundary_conditions;
    ifem::GridDescription                    solid_grid;
    ifem::solid::MaterialParameters          material;
    ifem::solid::SolidParameters             solid;
    ifem::coupling::CouplingParameters       coupling;
    ifem::IFEMParameters                     ifem;
    double                                   time_step = 5e-3;
    double                                   end_time  = 1;
    std::string  runs  = "1, 0.5, backward euler | 1, 2, backward euler";
    unsigned int steps = 400;
  };

  // @sect3{The objects of one run}
  //
  // What step-4 built in its run_one(), as one object: the fluid on its mesh, the solid,
  // the coupling between them, and what IFEMSolver needs to know of the physics (the
  // fluid's density and viscosity, gravity, the tethered nodes). They refer to each other
  // in this order and are built in it.
  struct Model
  {
    Model(const Parameters                      &parameters,
          const ifem::fluid::FluidParameters    &fluid_parameters,
          const ifem::solid::MaterialParameters &material,
          TimerOutput                           &timer)
      : triangulation(MPI_COMM_WORLD)
      , boundary_conditions(parameters.boundary_conditions)
    {
      parameters.fluid_grid.create(triangulation);
      boundary_conditions.set_time(0);
      fluid = std::make_unique<ifem::fluid::NavierStokes<2>>(triangulation,
                                                             fluid_parameters,
                                                             boundary_conditions,
                                                             timer);
      fluid->setup();
      ifem::fluid::apply_initial_velocity(*fluid, fluid_parameters, boundary_conditions, 0.);
      solid    = std::make_unique<ifem::solid::LagrangianSolid<2>>(parameters.solid_grid,
                                                                material,
                                                                parameters.solid.degree,
                                                                MPI_COMM_WORLD);
      coupling = std::make_unique<ifem::coupling::CouplingOperator<2>>(
        fluid->get_dof_handler(),
        fluid->get_mapping(),
        ifem::coupling::create_kernel<2>(parameters.coupling, fluid->get_fe().base_element(0)));
      physics.fluid_density   = parameters.fluid.density;
      physics.fluid_viscosity = parameters.fluid.viscosity;
      physics.gravity         = parameters.solid.gravity;
      physics.tethered_nodes =
        solid->boundary_nodes(parameters.solid.fixed_boundary_ids, "Solid/Fixed boundary ids");
    }

    parallel::distributed::Triangulation<2>              triangulation;
    ifem::fluid::BoundaryConditions<2>                   boundary_conditions;
    std::unique_ptr<ifem::fluid::NavierStokes<2>>        fluid;
    std::unique_ptr<ifem::solid::LagrangianSolid<2>>     solid;
    std::unique_ptr<ifem::coupling::CouplingOperator<2>> coupling;
    ifem::IFEMSolver<2>::Physics                         physics;
  };

  // @sect3{The Leaflet class}
  class Leaflet
  {
  public:
    Leaflet(const Parameters &parameters, const bool print_timing);

    void
    run();

  private:
    /** One run of the explicit coupling study. */
    struct ExplicitRun
    {
      double                  rho_s       = 1;
      double                  factor      = 1;
      ifem::fluid::TimeScheme time_scheme = ifem::fluid::TimeScheme::backward_euler;
    };

    /** The runs of `Explicit coupling study/Runs`; InputError naming it if malformed. */
    std::vector<ExplicitRun>
    explicit_runs() const;

    void
    explicit_run(const ExplicitRun &run);

    void
    semi_implicit_run();

    void
    write_picture() const;

    /** An explicit run's largest solid point speed after each step, until it stopped. */
    struct History
    {
      ExplicitRun         run;
      std::vector<double> speeds;
    };
    std::vector<History> histories;

    const Parameters  &parameters;
    const bool         print_timing;
    ConditionalOStream pcout;
    TimerOutput        timer;
  };



  Leaflet::Leaflet(const Parameters &parameters, const bool print_timing)
    : parameters(parameters)
    , print_timing(print_timing)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
  {
  }



  // @sect4{Leaflet::explicit_runs}
  //
  // The runs as the parameter file lists them, e.g. `1, 0.5, backward euler | 6, 2, bdf2`.
  std::vector<Leaflet::ExplicitRun>
  Leaflet::explicit_runs() const
  {
    std::vector<ExplicitRun> runs;
    for (const std::string &entry : Utilities::split_string_list(parameters.runs, '|'))
      {
        const auto fields = Utilities::split_string_list(entry, ',');
        IFEM_CHECK_INPUT(fields.size() == 3 &&
                           (fields[2] == "backward euler" || fields[2] == "bdf2"),
                         "Explicit coupling study/Runs: '" + entry +
                           "' is not 'rho_s, factor, backward euler|bdf2'");
        ExplicitRun run;
        try
          {
            run.rho_s  = Utilities::string_to_double(fields[0]);
            run.factor = Utilities::string_to_double(fields[1]);
          }
        catch (...)
          {
            throw ifem::InputError("Explicit coupling study/Runs: '" + entry +
                                   "' does not start with two numbers");
          }
        IFEM_CHECK_INPUT(run.rho_s > 0 && run.factor > 0,
                         "Explicit coupling study/Runs: '" + entry +
                           "': the density and the factor must be positive");
        run.time_scheme = fields[2] == "bdf2" ? ifem::fluid::TimeScheme::bdf2 :
                                                ifem::fluid::TimeScheme::backward_euler;
        runs.push_back(run);
      }
    return runs;
  }



  // @sect4{Leaflet::explicit_run}
  //
  // One run of the explicit coupling, with the solid's density, the fluid's time scheme
  // and the time step (a multiple of the elastic bound) of @p run. First the two estimates
  // of its stability, as the `ifem` runner's start-up report makes them:
  //
  // - the elastic bound dt < C (a/2)^2 h_f sqrt(rho / M), a closed formula in the fluid's
  //   node spacing h_f, the kernel's half-width a (in node spacings), the fluid's density
  //   and the solid's p-wave modulus M, with C = 1.6 calibrated on the stability map of
  //   doc/stability.md (`IFEM/Time step bound constant`);
  // - the sign-flip eigenvalue lambda at the time step: the largest lambda of
  //   Phi^T (M_e + dt^2 K / 4) Phi w = lambda (c rho M_f + dt mu A / 2) w, where M_e holds
  //   the solid points' excess masses (1 - rho/rho_s) m_I, K is the solid's tangent
  //   stiffness and the right-hand side the fluid's mass and viscous operators (c = 2 with
  //   BDF2, 1 with backward Euler). The mode that changes sign every step grows when
  //   lambda > 1. Its two parts tell which way out there is: the elastic one (dt^2 K / 4)
  //   shrinks with the time step, the excess inertia (M_e) does not.
  //
  // Then the run itself, of at most `Steps` steps, on a fresh model: the library's
  // IFEMSolver stops a run that goes bad with RunAborted (an inverted element, a force
  // that is not finite, or the fluid's CFL number jumping above its limit), which the
  // program reports with the step it happened in. A run that lasts is judged by its
  // largest point speed: at the end, against its largest over the first tenth of the run.
  void
  Leaflet::explicit_run(const ExplicitRun &run)
  {
    ifem::solid::MaterialParameters material      = parameters.material;
    material.density                              = run.rho_s;
    ifem::fluid::FluidParameters fluid_parameters = parameters.fluid;
    fluid_parameters.time_scheme                  = run.time_scheme;
    ifem::IFEMParameters ifem_parameters          = parameters.ifem;
    ifem_parameters.scheme = ifem::IFEMParameters::Scheme::explicit_force;
    const bool bdf2        = run.time_scheme == ifem::fluid::TimeScheme::bdf2;

    Model               model(parameters, fluid_parameters, material, timer);
    auto               &fluid = *model.fluid;
    auto               &solid = *model.solid;
    ifem::IFEMSolver<2> solver(
      fluid, solid, *model.coupling, ifem_parameters, model.physics, timer);
    solver.initialise();

    const double h_f = ifem::node_spacing_range<2>(model.triangulation,
                                                   parameters.fluid.velocity_degree,
                                                   MPI_COMM_WORLD)
                         .first;
    const auto bound =
      ifem::estimate_explicit_coupling_bound(fluid,
                                             h_f,
                                             parameters.fluid.density,
                                             solid,
                                             solver.lumped_mass(),
                                             *model.coupling,
                                             ifem::boundary_marks(fluid, *model.coupling),
                                             model.coupling->get_kernel().half_width(),
                                             ifem_parameters.time_step_bound_constant);
    const double dt = run.factor * bound.elastic;
    pcout << "explicit, rho_s = " << run.rho_s << " (excess mass " << std::fixed
          << std::setprecision(3) << 1 - parameters.fluid.density / run.rho_s << " m), "
          << (bdf2 ? "bdf2" : "backward euler") << ", dt = " << std::defaultfloat << run.factor
          << " x the elastic bound " << std::setprecision(4) << bound.elastic
          << " (M = " << solid.get_material().p_wave_modulus() << ", h_f = " << h_f << ")\n";

    {
      SparseMatrix<double> stiffness;
      Vector<double>       internal_force;
      solid.tangent_stiffness(solid.displacement, stiffness, internal_force);
      const ifem::SignFlipEigenvalue<2> sign_flip(fluid,
                                                  *model.coupling,
                                                  parameters.fluid.density,
                                                  parameters.fluid.viscosity,
                                                  dt,
                                                  bdf2,
                                                  parameters.fluid.direct_solver_package);
      const auto lambda = [&](const double mass_weight, const double stiffness_weight) {
        return sign_flip
          .largest(ifem::solid_mode_operator(solid,
                                             solver.lumped_mass(),
                                             parameters.fluid.density,
                                             mass_weight,
                                             stiffness_weight,
                                             stiffness))
          .ratio;
      };
      pcout << "  sign-flip eigenvalue " << std::setprecision(3) << lambda(1, dt * dt / 4)
            << " (excess inertia " << lambda(1, 0) << ", elasticity " << lambda(0, dt * dt / 4)
            << ")\n";
    }

    histories.push_back({run, {}});
    auto        &speeds = histories.back().speeds;
    unsigned int step   = 0;
    Timer        wall_clock;
    try
      {
        for (step = 1; step <= parameters.steps; ++step)
          {
            solver.advance(dt);
            speeds.push_back(solver.point_velocity().linfty_norm());
          }
        const double early =
          *std::max_element(speeds.begin(),
                            speeds.begin() + std::max(1u, parameters.steps / 10));
        pcout << "  " << parameters.steps << " steps; the largest point speed at the end "
              << std::setprecision(3) << speeds.back() << ", " << speeds.back() / early
              << " times its largest over the first tenth";
        if (print_timing)
          pcout << " (" << std::fixed << std::setprecision(1)
                << 1e3 * wall_clock.wall_time() / parameters.steps << " ms per step)"
                << std::defaultfloat;
        pcout << "\n";
      }
    catch (const ifem::RunAborted &e)
      {
        pcout << "  stopped in step " << step << ": " << e.what() << "\n";
      }
  }



  // @sect4{Leaflet::semi_implicit_run}
  //
  // The scene as the parameter file has it (`IFEM/Coupling scheme = semi-implicit`, the
  // leaflet 6 times denser than the fluid) at the fluid's time step. IFEMSolver linearises
  // the interaction force about the step's start, F = F_rem - C Phi v^{n+1} with
  // C = (1 - rho/rho_s) M / dt + dt K (and the tethers), and hands Phi^T C Phi to the fluid
  // as an added operator, so that the fluid's step solves for the velocity that the
  // solid's inertia and stiffness resist: nothing lags.
  //
  // The program prints the leaflet's tip (its reference corner (0.95, 0.4)) at a quarter,
  // half, three quarters and the end of the run, and checks the coupling's power
  // identity in every step: the power the solid's force does at the interpolated
  // velocity, sum_I F_I . v_I, is the power the spread force does on the fluid, b . v
  // (Phi and its transpose: the discrete energy exchange is exact).
  void
  Leaflet::semi_implicit_run()
  {
    Timer                wall_clock;
    ifem::IFEMParameters ifem_parameters = parameters.ifem;
    ifem_parameters.check_power_identity = true;
    IFEM_CHECK_INPUT(ifem_parameters.scheme == ifem::IFEMParameters::Scheme::semi_implicit,
                     "IFEM/Coupling scheme: step-5's last run is the semi-implicit one");
    Model model(parameters, parameters.fluid, parameters.material, timer);
    // After the impulsive start (the inflow is on at t = 0) BDF2's history must not reach
    // across the first step, which holds the solid's whole response to the jump: two
    // backward Euler steps, as the `ifem` runner takes with this coupling (doc/fluid.md).
    model.fluid->set_impulsive_start_steps(2);
    ifem::IFEMSolver<2> solver(
      *model.fluid, *model.solid, *model.coupling, ifem_parameters, model.physics, timer);
    solver.initialise();

    const auto        &solid = *model.solid;
    const unsigned int tip =
      solid.node_at(Point<2>(0.95, 0.4), "the leaflet's tip (0.95, 0.4)");
    const double       dt      = parameters.time_step;
    const unsigned int n_steps = std::lround(parameters.end_time / dt);
    IFEM_CHECK_INPUT(n_steps >= 4 && n_steps % 4 == 0,
                     "Time/End time: must be a multiple of four time steps");
    pcout << "semi-implicit, rho_s = " << solid.density() << ", dt = " << dt << ": "
          << model.fluid->n_dofs() << " fluid DoFs, " << solid.n_nodes() << " solid nodes, "
          << n_steps << " steps\n";
    double power_error = 0;
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        solver.advance(dt);
        const auto [solid_power, fluid_power] = solver.power();
        power_error                           = std::max(power_error,
                               std::abs(solid_power - fluid_power) /
                                 std::max(std::abs(solid_power), 1e-300));
        if (step % (n_steps / 4) == 0)
          pcout << "  t = " << std::fixed << std::setprecision(3) << solver.time()
                << ": tip at (" << std::setprecision(6) << solid.current_node(tip)[0] << ", "
                << solid.current_node(tip)[1] << ")" << std::defaultfloat << "\n";
      }
    pcout << "  power identity: largest |F . (Phi v) - (Phi^T F) . v| / |F . (Phi v)| over "
             "the steps "
          << std::scientific << std::setprecision(0) << std::max(power_error, 1e-17)
          << std::defaultfloat << "\n";
    if (print_timing)
      pcout << "  wall " << std::fixed << std::setprecision(1) << wall_clock.wall_time() << " s"
            << std::defaultfloat << "\n";
  }



  // @sect4{Leaflet::write_picture}
  //
  // The explicit runs' largest point speed max_I |v_I| against the step, on a logarithmic
  // scale (`step-5-explicit.svg`): a stable run stays at the speed the inflow gives the
  // leaflet, an unstable one grows by a factor per step until the run is stopped.
  void
  Leaflet::write_picture() const
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0 || histories.empty())
      return;
    const double width = 660, height = 360, left = 60, right = 250, bottom = 50, top = 30;
    double       v_min = 1e300, v_max = 0;
    for (const History &h : histories)
      for (const double v : h.speeds)
        if (v > 0)
          {
            v_min = std::min(v_min, v);
            v_max = std::max(v_max, v);
          }
    const double lo = std::floor(std::log10(v_min)), hi = std::ceil(std::log10(v_max));
    const auto   x = [&](const double step) {
      return left + (width - left - right) * step / parameters.steps;
    };
    const auto y = [&](const double v) {
      return height - bottom - (height - top - bottom) * (std::log10(v) - lo) / (hi - lo);
    };
    std::ofstream svg("step-5-explicit.svg");
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
        << height << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<path d=\"M " << x(0) << ' ' << top << " L " << x(0) << ' ' << height - bottom
        << " L " << x(parameters.steps) << ' ' << height - bottom
        << "\" stroke=\"black\" fill=\"none\"/>\n";
    for (double e = lo; e <= hi; ++e)
      svg << "<text x=\"" << left - 45 << "\" y=\"" << y(std::pow(10., e)) + 4 << "\">1e" << e
          << "</text>\n";
    for (unsigned int i = 0; i <= 4; ++i)
      svg << "<text x=\"" << x(parameters.steps * i / 4.) - 10 << "\" y=\""
          << height - bottom + 18 << "\">" << parameters.steps * i / 4 << "</text>\n";
    svg << "<text x=\"" << x(parameters.steps / 2.) - 15 << "\" y=\"" << height - 12
        << "\">step</text>\n<text x=\"" << left - 45 << "\" y=\"" << top - 12
        << "\">the explicit runs' largest solid point speed</text>\n";
    const char *colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
    for (unsigned int i = 0; i < histories.size(); ++i)
      {
        const History &h      = histories[i];
        const char    *colour = colours[i % 5];
        svg << "<polyline fill=\"none\" stroke=\"" << colour
            << "\" stroke-width=\"2\" points=\"";
        for (unsigned int k = 0; k < h.speeds.size(); ++k)
          if (h.speeds[k] > 0)
            svg << x(k + 1) << ',' << y(h.speeds[k]) << ' ';
        const double ly = top + 20 + 20 * i, lx = width - right + 15;
        svg << "\"/>\n<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 25
            << "\" y2=\"" << ly << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n"
            << "<text x=\"" << lx + 32 << "\" y=\"" << ly + 4 << "\">rho_s = " << h.run.rho_s
            << ", " << h.run.factor << " x bound, "
            << (h.run.time_scheme == ifem::fluid::TimeScheme::bdf2 ? "BDF2" : "BE")
            << "</text>\n";
      }
    svg << "</svg>\n";
  }



  // @sect4{Leaflet::run}
  void
  Leaflet::run()
  {
    pcout << "OpenIFEM's leaflet: the explicit coupling's limits, then the semi-implicit "
             "coupling\n";
    for (const ExplicitRun &run : explicit_runs())
      explicit_run(run);
    write_picture();
    semi_implicit_run();
    if (print_timing)
      timer.print_summary();
  }
} // namespace Step5



// @sect3{The main function}
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

      std::string prm_file     = "step-5.prm";
      bool        print_timing = false;
      for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--timing")
          print_timing = true;
        else
          prm_file = argv[i];

      Step5::Parameters parameters;
      ParameterHandler  prm;
      parameters.add_parameters(prm);
      prm.parse_input(prm_file);
      parameters.fluid.check();
      parameters.material.check();
      parameters.solid.check(2);

      Step5::Leaflet study(parameters, print_timing);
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
