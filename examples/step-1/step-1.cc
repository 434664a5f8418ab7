/* ifem tutorial step-1: the Taylor-Hood fluid alone, on the DFG 2D-1 benchmark.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-1 [step-1.prm] [--timing]`.
 */

// @sect3{Include files}
//
// deal.II's MPI set-up, parameter handling, the distributed triangulation and a timer;
// then the three ifem classes this step is about: the description of a grid as it is
// written in a parameter file, the Navier-Stokes solver of the fluid module and its
// boundary conditions, and the flow functionals (drag, lift, pressures) it can evaluate.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <ifem/base/grid_description.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/flow_functionals.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace Step1
{
  using namespace dealii;

  // @sect3{The reference values}
  //
  // The benchmark's drag and lift coefficients and the pressure difference between the
  // front and the back of the cylinder, computed by John and Matthies (2001) on meshes far
  // finer than ours (Schaefer and Turek's 1996 paper gives the intervals 5.57-5.59,
  // 0.0104-0.0110 and 0.1172-0.1176). They are what the program's errors are measured
  // against: nothing below is compared with a number the program produced itself.
  struct DFG2D1Reference
  {
    static constexpr double drag                = 5.57953523384;
    static constexpr double lift                = 0.010618948146;
    static constexpr double pressure_difference = 0.11752016697;

    // The intervals the 1996 benchmark accepted for cD and cL.
    static constexpr double drag_interval[2] = {5.57, 5.59};
    static constexpr double lift_interval[2] = {0.0104, 0.0110};
  };

  // @sect3{The parameters}
  //
  // Every number of the problem comes from the parameter file, declared by the library's
  // own parameter structures, each in its subsection (the same ones, with the same entries,
  // as in the `ifem` scene runner's files: compare prm/dfg_2d1.prm). The only entry of this
  // program's own is the list of refinement levels of the convergence study.
  struct Parameters
  {
    Parameters()
      : grid("Fluid grid", "channel_with_cylinder", "0.03 : 2 : 2.0 : true", 0)
    {
    }

    void
    add_parameters(ParameterHandler &prm)
    {
      grid.add_parameters(prm);
      fluid.add_parameters(prm);
      boundary_conditions.add_parameters(prm);
      functionals.add_parameters(prm);
      prm.enter_subsection("Convergence study");
      prm.add_parameter("Levels",
                        levels,
                        "The global refinements of the fluid grid to solve on, one run "
                        "each, coarsest first.");
      prm.leave_subsection();
    }

    ifem::GridDescription                    grid;
    ifem::fluid::FluidParameters             fluid;
    ifem::fluid::BoundaryConditionParameters boundary_conditions;
    ifem::fluid::FlowFunctionalParameters    functionals;
    std::vector<unsigned int>                levels = {0, 1, 2};
  };

  // @sect3{The DFG2D1 class}
  //
  // One object runs the whole study: for each refinement level it builds the mesh, solves
  // the steady equations and prints the functionals with their errors.
  class DFG2D1
  {
  public:
    DFG2D1(const Parameters &parameters, const bool print_timing);

    void
    run();

  private:
    /** Solves on the grid refined @p level times; returns cD, cL and dp. */
    std::array<double, 3>
    solve_on_level(const unsigned int level);

    const Parameters  &parameters;
    const bool         print_timing;
    MPI_Comm           communicator;
    ConditionalOStream pcout;
    TimerOutput        timer;
  };



  DFG2D1::DFG2D1(const Parameters &parameters, const bool print_timing)
    : parameters(parameters)
    , print_timing(print_timing)
    , communicator(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
  {
  }



  // @sect4{DFG2D1::solve_on_level}
  //
  // The mesh: deal.II's `GridGenerator::channel_with_cylinder`, which the grid
  // description names by its generator and arguments (the cylinder's boundary id is 2,
  // the inflow's 0, the outflow's 1, the walls' 3), refined globally @p level times. The
  // triangulation is a parallel::distributed one, as the fluid solver needs (the program
  // runs unchanged on several MPI ranks).
  std::array<double, 3>
  DFG2D1::solve_on_level(const unsigned int level)
  {
    Timer                                   wall_clock;
    parallel::distributed::Triangulation<2> triangulation(communicator);
    parameters.grid.create(triangulation);
    triangulation.refine_global(level);

    // The boundary conditions are parsed functions of (x, y, t) with the constants of the
    // parameter file; the solver evaluates them itself. The timer (a member: it sums over
    // the levels) collects the solver's sections (assembly, factorisation,
    // back-substitution) for the summary that `--timing` prints at the end.
    ifem::fluid::BoundaryConditions<2> boundary_conditions(parameters.boundary_conditions);

    // The solver owns the DoFHandler of the Taylor-Hood pair Q2/Q1, the constraints, the
    // matrix and the solution. `setup()` distributes the DoFs and sets the velocity to zero
    // with the Dirichlet values; `solve_steady()` runs Newton's method on the steady
    // equations from a Stokes solution, each step a direct (MUMPS) solve of the whole
    // saddle-point system.
    ifem::fluid::NavierStokes<2> fluid(triangulation,
                                       parameters.fluid,
                                       boundary_conditions,
                                       timer);
    fluid.setup();
    const unsigned int iterations = fluid.solve_steady();

    // The functionals: the drag and lift coefficients c = 2 F / (rho U^2 D) on the
    // cylinder (the force from the residual of the momentum equation tested with the
    // boundary's shape functions, which converges at twice the rate of integrating the
    // stress on the boundary) and the pressures at the two points. evaluate() returns them
    // in the order of columns(): cD_2, cL_2, p_0, p_1, dp.
    const ifem::fluid::FlowFunctionals<2> functionals(parameters.functionals);
    const std::vector<double> values = functionals.evaluate(fluid, parameters.fluid.density);
    const double              drag = values[0], lift = values[1], dp = values[4];

    const auto relative_error = [](const double value, const double reference) {
      return std::abs(value - reference) / std::abs(reference);
    };
    pcout << std::setw(5) << level << std::setw(9) << fluid.n_dofs() << std::setw(4)
          << iterations << std::fixed << std::setprecision(7) << std::setw(12) << drag
          << std::scientific << std::setprecision(2) << std::setw(10)
          << relative_error(drag, DFG2D1Reference::drag) << std::fixed << std::setprecision(7)
          << std::setw(12) << lift << std::scientific << std::setprecision(2) << std::setw(10)
          << relative_error(lift, DFG2D1Reference::lift) << std::fixed << std::setprecision(7)
          << std::setw(12) << dp << std::scientific << std::setprecision(2) << std::setw(10)
          << relative_error(dp, DFG2D1Reference::pressure_difference);
    if (print_timing)
      pcout << std::fixed << std::setprecision(2) << std::setw(9) << wall_clock.wall_time();
    pcout << std::defaultfloat << std::endl;
    return {{drag, lift, dp}};
  }



  // @sect4{DFG2D1::run}
  //
  // A header, then one line per level. The errors halve roughly fourfold per level for
  // the drag (the functional is computed from the residual, superconvergent) until the
  // cylinder's boundary approximation (a degree-2 mapping) takes over.
  void
  DFG2D1::run()
  {
    pcout << "DFG 2D-1 (Re = 20): drag, lift and pressure difference against the reference "
             "(John & Matthies 2001)\n";
    pcout << "level     DoFs  it          cD     error          cL     error          dp "
             "    error"
          << (print_timing ? "   wall s" : "") << "\n";
    std::array<double, 3> finest = {};
    for (const unsigned int level : parameters.levels)
      finest = solve_on_level(level);

    // The last line is the benchmark's own verdict on the finest mesh: whether cD and cL
    // lie in the intervals the 1996 comparison of 17 codes accepted.
    const auto in = [](const double value, const double(&interval)[2]) {
      return (interval[0] <= value && value <= interval[1]) ? "yes" : "no";
    };
    pcout << "finest level: cD in [5.57, 5.59]: "
          << in(finest[0], DFG2D1Reference::drag_interval)
          << ", cL in [0.0104, 0.0110]: " << in(finest[1], DFG2D1Reference::lift_interval)
          << std::endl;
    if (print_timing)
      timer.print_summary();
  }
} // namespace Step1



// @sect3{The main function}
//
// MPI first (deal.II's and Trilinos' solvers need it), then the parameters: declared,
// then read from the file named on the command line (step-1.prm by default). Errors in the
// file stop the program with ParameterHandler's message, which names the entry.
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

      std::string prm_file     = "step-1.prm";
      bool        print_timing = false;
      for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--timing")
          print_timing = true;
        else
          prm_file = argv[i];

      Step1::Parameters parameters;
      ParameterHandler  prm;
      parameters.add_parameters(prm);
      prm.parse_input(prm_file);
      parameters.fluid.check();

      Step1::DFG2D1 benchmark(parameters, print_timing);
      benchmark.run();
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
