#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <ifem/base/input_error.h>
#include <ifem/base/time_steps.h>
#include <ifem/base/step_agreement.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/app/fluid_scene.h>
#include <ifem/app/scene_output.h>
#include <ifem/fluid/fluid_setup.h>
#include <ifem/app/timed_run.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ifem
{
  namespace app
  {
    template <int dim>
    FluidScene<dim>::FluidScene(const SceneInput &input, const RunOptions &options)
      : Scene(input.scene, options)
      , grid(input.fluid_grid)
      , fluid_parameters(input.fluid)
      , boundary_conditions(input.boundary_conditions)
      , functionals(input.flow_functionals)
    {
    }



    template <int dim>
    void
    FluidScene<dim>::run()
    {
      for (unsigned int cycle = 0; cycle < scene.convergence_cycles; ++cycle)
        run_cycle(cycle);

      if (!scene.exact_solution.empty())
        {
          convergence.set_scientific("u L2", true);
          convergence.set_scientific("u H1", true);
          convergence.set_scientific("p L2", true);
          for (const auto *c : {"u L2", "u H1", "p L2"})
            convergence.set_precision(c, 4);
          if (scene.convergence_cycles > 1)
            {
              // rates per halving of h, or per halving of dt when only dt is refined
              const std::string  reference = scene.refine_mesh ? "cells" : "steps";
              const unsigned int exponent  = scene.refine_mesh ? dim : 1;
              for (const auto *c : {"u L2", "u H1", "p L2"})
                convergence.evaluate_convergence_rates(c,
                                                       reference,
                                                       ConvergenceTable::reduction_rate_log2,
                                                       exponent);
            }
          pcout << "\nErrors against the exact solution:\n";
          if (pcout.is_active())
            convergence.write_text(std::cout);
        }
    }



    template <int dim>
    void
    FluidScene<dim>::run_cycle(const unsigned int cycle)
    {
      timed([&](TimerOutput &timer) { run_cycle(cycle, timer); });
    }



    /** What one cycle of the scene works with. */
    template <int dim>
    struct FluidScene<dim>::Run
    {
      Run(const SceneParameters &scene,
          const MPI_Comm         comm,
          TimerOutput           &timer,
          const bool             last_cycle)
        : output(scene, comm, timer, last_cycle) // only the last cycle writes files
        , series(output.add_series(scene.output_name))
      {
      }

      std::unique_ptr<fluid::NavierStokes<dim>> fluid;
      SceneOutput<dim>                          output;
      const unsigned int                        series;
      std::unique_ptr<io::CSVTable>             csv;    ///< the functionals over time
      std::vector<double>                       values; ///< the functionals' last values

      /** A record of the flow at @p t. */
      void
      write(const double t, const unsigned int degree)
      {
        if (!output.writes_records())
          return;
        DataOut<dim> data_out;
        data_out.attach_dof_handler(fluid->get_dof_handler());
        fluid->attach_output(data_out);
        output.write(series, data_out, fluid->get_mapping(), degree, t);
      }
    };



    template <int dim>
    void
    FluidScene<dim>::run_cycle(const unsigned int cycle, TimerOutput &timer)
    {
      Timer wall_clock;

      parallel::distributed::Triangulation<dim> triangulation(mpi_communicator);
      grid.create(triangulation);
      if (scene.refine_mesh)
        triangulation.refine_global(cycle);

      Run run(scene, mpi_communicator, timer, cycle + 1 == scene.convergence_cycles);
      boundary_conditions.set_time(scene.start_time);
      run.fluid = std::make_unique<fluid::NavierStokes<dim>>(triangulation,
                                                             fluid_parameters,
                                                             boundary_conditions,
                                                             timer);
      fluid::NavierStokes<dim> &fluid = *run.fluid;
      fluid.setup(scene.start_time);
      fluid::apply_initial_velocity(fluid,
                                    fluid_parameters,
                                    boundary_conditions,
                                    scene.start_time);

      const bool steady = fluid_parameters.time_scheme == fluid::TimeScheme::steady;
      pcout << fluid::describe_fluid(fluid,
                                     fluid_parameters,
                                     triangulation,
                                     boundary_conditions,
                                     scene.convergence_cycles > 1 ?
                                       "Fluid (cycle " + std::to_string(cycle) + ")" :
                                       "Fluid");

      std::vector<std::string> columns = {"time"};
      for (const auto &c : functionals.columns())
        columns.push_back(c);
      run.csv = run.output.make_table(scene.output_name + "_functionals.csv",
                                      columns,
                                      !functionals.empty());

      const unsigned int degree        = fluid_parameters.velocity_degree;
      unsigned int       n_steps_taken = 0;
      try
        {
          if (steady)
            {
              const unsigned int its = fluid.solve_steady();
              pcout << "  steady Newton: converged, final residual " << std::scientific
                    << std::setprecision(1) << fluid.last_residual() << std::defaultfloat
                    << (options.print_timing ? " (" + std::to_string(its) + " iterations)" : "")
                    << "\n";
              record_functionals(run, fluid.time(), timer);
              print_functionals(run);
              run.write(fluid.time(), degree);
            }
          else
            {
              record_functionals(run, fluid.time(), timer);
              run.write(fluid.time(), degree);
              n_steps_taken = run_steps(run, time_step(cycle), wall_clock, timer);
              pcout << "  final time " << fluid.time() << "\n";
              print_functionals(run);
            }
        }
      catch (const RunAborted &)
        {
          // the fluid still holds the last accepted state: write it, then stop
          if (run.output.writes_records())
            {
              run.write(fluid.time(), degree);
              pcout << "  run aborted after t = " << fluid.time() << "; the last good state is "
                    << run.output.directory() << "/" << scene.output_name << ".pvd, record "
                    << run.output.series(run.series).size() - 1 << std::endl;
            }
          else
            pcout << "  run aborted after t = " << fluid.time() << std::endl;
          throw;
        }

      if (!scene.exact_solution.empty())
        {
          auto exact = make_parsed_function<dim>(scene.exact_solution,
                                                 dim + 1,
                                                 boundary_conditions.constants(),
                                                 "Verification/Exact solution");
          exact->set_time(fluid.time());
          const auto errors = fluid.errors_against(*exact);
          convergence.add_value("cycle", cycle);
          convergence.add_value("cells", triangulation.n_global_active_cells());
          convergence.add_value("dofs", fluid.n_dofs());
          if (!steady)
            {
              convergence.add_value("dt", time_step(cycle));
              convergence.add_value("steps", n_steps_taken);
            }
          convergence.add_value("u L2", errors[0]);
          convergence.add_value("u H1", errors[1]);
          convergence.add_value("p L2", errors[2]);
        }

      if (options.print_timing)
        {
          if (fluid_parameters.linear_solver == fluid::LinearSolver::fgmres)
            pcout << fluid::describe(fluid.fgmres_statistics()) << "\n";
          pcout << "  wall time " << std::fixed << std::setprecision(2)
                << wall_clock.wall_time() << " s" << std::defaultfloat << "\n";
        }
    }



    template <int dim>
    double
    FluidScene<dim>::time_step(const unsigned int cycle) const
    {
      return scene.time_step / (scene.halve_time_step ? std::pow(2.0, cycle) : 1.0);
    }



    template <int dim>
    unsigned int
    FluidScene<dim>::run_steps(Run &run, const double dt, Timer &wall_clock, TimerOutput &timer)
    {
      fluid::NavierStokes<dim> &fluid = *run.fluid;
      const unsigned int n_steps      = TimeSteps::count(scene.end_time - scene.start_time, dt);
      // a failed step is undone on every rank together (StepAgreement)
      StepAgreement agreement(mpi_communicator, scene.agreement_timeout, scene.fault_injection);
      // the fluid starts at the scene's start time
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          // the last step ends at the end time; it keeps dt (and a factorisation)
          // when it differs from dt by round-off only
          const double remaining = scene.end_time - fluid.time();
          const double used_dt   = step == n_steps ? TimeSteps::last(remaining, dt) : dt;
          unsigned int its       = 0;
          {
            const auto         start = fluid.get_state();
            std::ostringstream label;
            label << "the step to t = " << std::setprecision(6) << fluid.time() + used_dt;
            agreement.run([&]() { its = fluid.advance(used_dt); },
                          [&]() { fluid.set_state(start); },
                          label.str());
          }
          const double t = fluid.time();
          record_functionals(run, t, timer);
          if (run.output.progress_due(step, n_steps))
            {
              pcout << "  step " << std::setw(6) << step << "  t = " << std::scientific
                    << std::setprecision(4) << t << "  dt = " << std::setprecision(2) << used_dt
                    << "  CFL = " << std::fixed << std::setprecision(3)
                    << fluid.cfl_number(used_dt) << std::scientific << std::setprecision(2)
                    << "  residual0 = " << fluid.last_residual() << std::defaultfloat;
              if (fluid_parameters.convection == fluid::Convection::newton)
                pcout << "  Newton its = " << its;
              // iteration counts differ between library versions: not in test output
              if (fluid_parameters.linear_solver == fluid::LinearSolver::fgmres &&
                  options.print_timing)
                pcout << "  FGMRES its = " << fluid.linear_iterations();
              if (options.print_timing)
                pcout << "  wall = " << std::fixed << std::setprecision(1)
                      << wall_clock.wall_time() << " s" << std::defaultfloat;
              pcout << std::endl; // flushed: long runs are followed with tail -f
            }
          if (run.output.output_due(step, n_steps))
            run.write(t, fluid_parameters.velocity_degree);
        }
      return n_steps;
    }



    template <int dim>
    void
    FluidScene<dim>::record_functionals(Run &run, const double t, TimerOutput &timer) const
    {
      if (functionals.empty())
        return;
      TimerOutput::Scope scope(timer, "fluid: functionals");
      run.values              = functionals.evaluate(*run.fluid, fluid_parameters.density);
      std::vector<double> row = {t};
      row.insert(row.end(), run.values.begin(), run.values.end());
      run.csv->add_row(row);
    }



    template <int dim>
    void
    FluidScene<dim>::print_functionals(const Run &run) const
    {
      if (functionals.empty())
        return;
      const auto names = functionals.columns();
      pcout << "  ";
      for (unsigned int i = 0; i < names.size(); ++i)
        pcout << names[i] << " = " << std::setprecision(8) << run.values[i]
              << (i + 1 < names.size() ? ", " : "\n");
    }



    template class FluidScene<2>;
    template class FluidScene<3>;
  } // namespace app
} // namespace ifem
