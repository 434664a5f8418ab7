#include <deal.II/base/timer.h>

#include <ifem/base/input_error.h>
#include <ifem/base/step_agreement.h>
#include <ifem/app/solid_scene.h>
#include <ifem/io/csv_table.h>
#include <ifem/io/output_series.h>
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
    SolidScene<dim>::SolidScene(ParameterHandler      &prm,
                                const SceneParameters &scene,
                                const RunOptions      &options)
      : scene(scene)
      , options(options)
      , mpi_communicator(MPI_COMM_WORLD)
      , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      prm.enter_subsection("Solid grid");
      grid.section = "Solid grid";
      grid.parse_parameters(prm);
      prm.leave_subsection();
      material_parameters.parse_parameters(prm);
      solid_parameters.parse_parameters<dim>(prm);
    }



    template <int dim>
    void
    SolidScene<dim>::run()
    {
      run_timed(mpi_communicator, pcout, options.print_timing, [&](TimerOutput &timer) {
        run(timer);
      });
    }



    template <int dim>
    void
    SolidScene<dim>::run(TimerOutput &timer)
    {
      Timer                                        wall_clock;
      std::unique_ptr<solid::LagrangianSolid<dim>> solid_ptr;
      {
        TimerOutput::Scope scope(timer, "solid: setup");
        solid_ptr = std::make_unique<solid::LagrangianSolid<dim>>(grid,
                                                                  material_parameters,
                                                                  solid_parameters.degree,
                                                                  mpi_communicator);
      }
      solid::LagrangianSolid<dim> &solid = *solid_ptr;
      solid.time                         = scene.start_time;
      solid::StructuralSolver<dim> solver(solid, solid_parameters);

      const auto h = solid.cell_size_range();
      pcout << "Solid: " << solid.get_triangulation().n_active_cells() << " cells, "
            << solid.n_dofs() << " DoFs (" << solid.n_nodes() << " nodes), Q"
            << solid_parameters.degree << ", " << solid.get_material().name()
            << ", rho_s = " << solid.density() << ", "
            << Utilities::MPI::n_mpi_processes(mpi_communicator) << " MPI rank(s)\n"
            << "  cell diameters " << std::setprecision(4) << h.first << " ... " << h.second
            << ", analysis: " << (solid_parameters.dynamic ? "dynamic" : "static") << "\n";

      std::vector<unsigned int> tracked;
      std::vector<std::string>  columns = {solid_parameters.dynamic ? "time" : "load factor"};
      for (const auto &p : solid_parameters.tracked_points)
        {
          Point<dim> X;
          for (unsigned int d = 0; d < dim; ++d)
            X[d] = p[d];
          tracked.push_back(solid.node_at(X, "Solid/Tracked points"));
          const std::string label = std::to_string(tracked.size() - 1);
          for (unsigned int d = 0; d < dim; ++d)
            columns.push_back(std::string("u_") + "xyz"[d] + "(" + label + ")");
        }

      const std::string &dir      = scene.output_directory;
      const bool         is_root  = Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
      unsigned int       csv_rows = 0;
      io::CSVTable       csv(dir + "/solid_points.csv", columns, is_root && !tracked.empty());
      auto               record = [&](const double t) {
        std::vector<double> row = {t};
        for (const auto n : tracked)
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back(solid.displacement[solid.node_dofs(n)[d]]);
        csv.add_row(row);
        ++csv_rows;
      };
      auto print_tracked = [&]() {
        for (unsigned int i = 0; i < tracked.size(); ++i)
          {
            pcout << "  point " << i << " (" << solid.reference_node(tracked[i]) << "): u =";
            for (unsigned int d = 0; d < dim; ++d)
              pcout << ' ' << std::setprecision(6)
                    << solid.displacement[solid.node_dofs(tracked[i])[d]];
            pcout << "\n";
          }
      };

      io::OutputSeries series(dir,
                              "solid",
                              mpi_communicator,
                              scene.xdmf_output ? io::OutputSeries::Format::xdmf :
                                                  io::OutputSeries::Format::vtu);
      auto             write_vtu = [&](const double t) {
        if (scene.output_interval == 0)
          return;
        TimerOutput::Scope scope(timer, "output: VTU");
        DataOut<dim>       data_out;
        data_out.attach_dof_handler(solid.get_dof_handler());
        solid.attach_output(data_out);
        const auto mapping = solid.deformed_mapping();
        data_out.build_patches(*mapping,
                               scene.subdivisions ? scene.subdivisions :
                                                                solid_parameters.degree,
                               DataOut<dim>::curved_inner_cells);
        series.write(data_out, t);
      };

      Vector<double> last_good; // static: the state of the last converged load step
      // a failed step is undone on every rank together (StepAgreement)
      StepAgreement agreement(mpi_communicator, scene.agreement_timeout, scene.fault_injection);
      try
        {
          if (!solid_parameters.dynamic)
            {
              record(0);
              for (unsigned int s = 1; s <= solid_parameters.load_steps; ++s)
                {
                  const double load = double(s) / solid_parameters.load_steps;
                  last_good         = solid.displacement;
                  solid.time_label  = "load factor";
                  solid.time        = load;
                  unsigned int its  = 0;
                  {
                    TimerOutput::Scope scope(timer, "solid: static Newton");
                    // undone below: the displacement of the last converged load step
                    agreement.run([&]() { its = solver.solve_static(load); },
                                  []() {},
                                  "the load step to load factor " + std::to_string(load));
                  }
                  record(load);
                  pcout << "  load step " << s << "/" << solid_parameters.load_steps
                        << ": Newton converged";
                  // the round-off floor and iteration counts differ between machines
                  if (options.print_timing)
                    pcout << ", relative residual " << std::scientific << std::setprecision(1)
                          << solver.last_residual() << std::defaultfloat << " (" << its
                          << " iterations)";
                  pcout << std::endl;
                }
              write_vtu(1);
            }
          else
            {
              {
                TimerOutput::Scope scope(timer, "solid: dynamics");
                solver.initialise_dynamics();
              }
              record(solid.time);
              write_vtu(solid.time);
              const double       dt      = scene.time_step;
              const unsigned int n_steps = static_cast<unsigned int>(
                std::ceil((scene.end_time - scene.start_time) / dt - 1e-9));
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
                  record(solid.time);
                  if (scene.progress_interval &&
                      (step % scene.progress_interval == 0 || step == n_steps))
                    {
                      pcout << "  step " << std::setw(6) << step << "  t = " << std::scientific
                            << std::setprecision(4) << solid.time
                            << "  dt = " << std::setprecision(2) << dt;
                      if (!tracked.empty())
                        pcout << "  u(0) = " << std::setprecision(4)
                              << solid.displacement[solid.node_dofs(tracked[0])[0]] << ", "
                              << solid.displacement[solid.node_dofs(tracked[0])[1]];
                      pcout << std::defaultfloat;
                      if (options.print_timing)
                        pcout << "  Newton its = " << its << "  wall = " << std::fixed
                              << std::setprecision(1) << wall_clock.wall_time() << " s"
                              << std::defaultfloat;
                      pcout << std::endl;
                    }
                  if (scene.output_interval &&
                      (step % scene.output_interval == 0 || step == n_steps))
                    write_vtu(solid.time);
                }
              pcout << "  final time " << std::setprecision(6) << solid.time << "\n";
            }
        }
      catch (const RunAborted &)
        {
          // the solvers leave the last accepted state in the solid (static: restored here)
          if (!solid_parameters.dynamic)
            {
              solid.displacement = last_good;
              solid.time         = double(csv_rows - 1) / solid_parameters.load_steps;
            }
          write_vtu(solid.time);
          pcout << "  run stopped after " << solid.time_label << " = " << std::setprecision(6)
                << solid.time;
          if (scene.output_interval)
            pcout << "; the last good state is record " << series.size() - 1 << " of " << dir
                  << "/solid.pvd";
          pcout << std::endl;
          throw;
        }
      print_tracked();
      if (options.print_timing)
        pcout << "  wall time " << std::fixed << std::setprecision(2) << wall_clock.wall_time()
              << " s" << std::defaultfloat << "\n";
    }



    template class SolidScene<2>;
    template class SolidScene<3>;
  } // namespace app
} // namespace ifem
