#include <deal.II/base/timer.h>

#include <ifem/base/input_error.h>
#include <ifem/base/time_steps.h>
#include <ifem/base/step_agreement.h>
#include <ifem/app/scene_output.h>
#include <ifem/app/solid_scene.h>
#include <ifem/app/timed_run.h>
#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/structural_solver.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ifem
{
  namespace app
  {
    template <int dim>
    SolidScene<dim>::SolidScene(const SceneInput &input, const RunOptions &options)
      : Scene(input.scene, options)
      , grid(input.solid_grid)
      , material_parameters(input.material)
      , solid_parameters(input.solid)
    {
    }



    template <int dim>
    void
    SolidScene<dim>::run()
    {
      timed([&](TimerOutput &timer) { run(timer); });
    }



    /** What one run of the scene works with. */
    template <int dim>
    struct SolidScene<dim>::Run
    {
      Run(const SceneParameters &scene, const MPI_Comm comm, TimerOutput &timer)
        : output(scene, comm, timer)
        , series(output.add_series("solid"))
      {
      }

      std::unique_ptr<solid::LagrangianSolid<dim>>  solid;
      std::unique_ptr<solid::StructuralSolver<dim>> solver;
      std::vector<unsigned int>                     tracked; ///< the tracked points' nodes
      SceneOutput<dim>                              output;
      const unsigned int                            series;
      std::unique_ptr<io::CSVTable>                 csv;
      unsigned int                                  csv_rows = 0;

      /** A row of the tracked points' displacements at @p t (time or load factor). */
      void
      record(const double t)
      {
        std::vector<double> row = {t};
        for (const auto n : tracked)
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back(solid->displacement[solid->node_dofs(n)[d]]);
        csv->add_row(row);
        ++csv_rows;
      }

      /** A record of the deformed solid at @p t. */
      void
      write(const double t, const unsigned int degree)
      {
        if (!output.writes_records())
          return;
        DataOut<dim> data_out;
        data_out.attach_dof_handler(solid->get_dof_handler());
        solid->attach_output(data_out);
        const auto mapping = solid->deformed_mapping();
        output.write(series, data_out, *mapping, degree, t);
      }
    };



    template <int dim>
    void
    SolidScene<dim>::run(TimerOutput &timer)
    {
      Timer wall_clock;
      Run   run(scene, mpi_communicator, timer);
      {
        TimerOutput::Scope scope(timer, "solid: setup");
        run.solid = std::make_unique<solid::LagrangianSolid<dim>>(grid,
                                                                  material_parameters,
                                                                  solid_parameters.degree,
                                                                  mpi_communicator);
      }
      solid::LagrangianSolid<dim> &solid = *run.solid;
      solid.time                         = scene.start_time;
      run.solver = std::make_unique<solid::StructuralSolver<dim>>(solid, solid_parameters);

      const auto h = solid.cell_size_range();
      pcout << "Solid: " << solid.get_triangulation().n_active_cells() << " cells, "
            << solid.n_dofs() << " DoFs (" << solid.n_nodes() << " nodes), Q"
            << solid_parameters.degree << ", " << solid.get_material().name()
            << ", rho_s = " << solid.density() << ", "
            << Utilities::MPI::n_mpi_processes(mpi_communicator) << " MPI rank(s)\n"
            << "  cell diameters " << std::setprecision(4) << h.first << " ... " << h.second
            << ", analysis: " << (solid_parameters.dynamic ? "dynamic" : "static") << "\n";

      std::vector<std::string> columns = {solid_parameters.dynamic ? "time" : "load factor"};
      for (const auto &p : solid_parameters.tracked_points)
        {
          Point<dim> X;
          for (unsigned int d = 0; d < dim; ++d)
            X[d] = p[d];
          run.tracked.push_back(solid.node_at(X, "Solid/Tracked points"));
          const std::string label = std::to_string(run.tracked.size() - 1);
          for (unsigned int d = 0; d < dim; ++d)
            columns.push_back(std::string("u_") + "xyz"[d] + "(" + label + ")");
        }
      run.csv = run.output.make_table("solid_points.csv", columns, !run.tracked.empty());

      Vector<double> last_good; // static: the state of the last converged load step
      // a failed step is undone on every rank together (StepAgreement)
      StepAgreement agreement(mpi_communicator, scene.agreement_timeout, scene.fault_injection);
      try
        {
          if (!solid_parameters.dynamic)
            run_static(run, agreement, last_good, timer);
          else
            run_dynamic(run, agreement, wall_clock, timer);
        }
      catch (const RunAborted &)
        {
          // the solvers leave the last accepted state in the solid (static: restored here)
          if (!solid_parameters.dynamic)
            {
              solid.displacement = last_good;
              solid.time         = double(run.csv_rows - 1) / solid_parameters.load_steps;
            }
          run.write(solid.time, solid_parameters.degree);
          pcout << "  run stopped after " << solid.time_label << " = " << std::setprecision(6)
                << solid.time;
          if (scene.output_interval)
            pcout << "; the last good state is record "
                  << run.output.series(run.series).size() - 1 << " of "
                  << run.output.directory() << "/solid.pvd";
          pcout << std::endl;
          throw;
        }
      for (unsigned int i = 0; i < run.tracked.size(); ++i)
        {
          pcout << "  point " << i << " (" << solid.reference_node(run.tracked[i]) << "): u =";
          for (unsigned int d = 0; d < dim; ++d)
            pcout << ' ' << std::setprecision(6)
                  << solid.displacement[solid.node_dofs(run.tracked[i])[d]];
          pcout << "\n";
        }
      if (options.print_timing)
        pcout << "  wall time " << std::fixed << std::setprecision(2) << wall_clock.wall_time()
              << " s" << std::defaultfloat << "\n";
    }



    template <int dim>
    void
    SolidScene<dim>::run_static(Run            &run,
                                StepAgreement  &agreement,
                                Vector<double> &last_good,
                                TimerOutput    &timer)
    {
      solid::LagrangianSolid<dim> &solid = *run.solid;
      run.record(0);
      for (unsigned int s = 1; s <= solid_parameters.load_steps; ++s)
        {
          const double load = double(s) / solid_parameters.load_steps;
          last_good         = solid.displacement;
          solid.time_label  = "load factor";
          solid.time        = load;
          unsigned int its  = 0;
          {
            TimerOutput::Scope scope(timer, "solid: static Newton");
            // undone by the caller: the displacement of the last converged load step
            agreement.run([&]() { its = run.solver->solve_static(load); },
                          []() {},
                          "the load step to load factor " + std::to_string(load));
          }
          run.record(load);
          pcout << "  load step " << s << "/" << solid_parameters.load_steps
                << ": Newton converged";
          // the round-off floor and iteration counts differ between machines
          if (options.print_timing)
            pcout << ", relative residual " << std::scientific << std::setprecision(1)
                  << run.solver->last_residual() << std::defaultfloat << " (" << its
                  << " iterations)";
          pcout << std::endl;
        }
      run.write(1, solid_parameters.degree);
    }



    template <int dim>
    void
    SolidScene<dim>::run_dynamic(Run           &run,
                                 StepAgreement &agreement,
                                 Timer         &wall_clock,
                                 TimerOutput   &timer)
    {
      solid::LagrangianSolid<dim>  &solid  = *run.solid;
      solid::StructuralSolver<dim> &solver = *run.solver;
      {
        TimerOutput::Scope scope(timer, "solid: dynamics");
        solver.initialise_dynamics();
      }
      run.record(solid.time);
      run.write(solid.time, solid_parameters.degree);
      const double       dt      = scene.time_step;
      const unsigned int n_steps = TimeSteps::count(scene.end_time - scene.start_time, dt);
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          unsigned int its = 0;
          {
            TimerOutput::Scope   scope(timer, "solid: dynamics");
            const Vector<double> u = solid.displacement, v = solid.velocity,
                                 a  = solver.acceleration();
            const double       time = solid.time;
            std::ostringstream label;
            label << "the step to t = " << std::setprecision(6) << time + dt;
            agreement.run([&]() { its = solver.advance(dt); },
                          [&]() {
                            solid.displacement = u;
                            solid.velocity     = v;
                            solver.set_acceleration(a);
                            solid.time = time;
                          },
                          label.str());
          }
          run.record(solid.time);
          if (run.output.progress_due(step, n_steps))
            {
              pcout << "  step " << std::setw(6) << step << "  t = " << std::scientific
                    << std::setprecision(4) << solid.time << "  dt = " << std::setprecision(2)
                    << dt;
              if (!run.tracked.empty())
                pcout << "  u(0) = " << std::setprecision(4)
                      << solid.displacement[solid.node_dofs(run.tracked[0])[0]] << ", "
                      << solid.displacement[solid.node_dofs(run.tracked[0])[1]];
              pcout << std::defaultfloat;
              if (options.print_timing)
                pcout << "  Newton its = " << its << "  wall = " << std::fixed
                      << std::setprecision(1) << wall_clock.wall_time() << " s"
                      << std::defaultfloat;
              pcout << std::endl;
            }
          if (run.output.output_due(step, n_steps))
            run.write(solid.time, solid_parameters.degree);
        }
      pcout << "  final time " << std::setprecision(6) << solid.time << "\n";
    }



    template class SolidScene<2>;
    template class SolidScene<3>;
  } // namespace app
} // namespace ifem
