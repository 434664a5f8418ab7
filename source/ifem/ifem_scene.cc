#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/fluid_setup.h>
#include <ifem/ifem/ifem_scene.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/timed_run.h>
#include <ifem/io/checkpoint.h>
#include <ifem/io/csv_table.h>
#include <ifem/io/output_series.h>
#include <ifem/solid/lagrangian_solid.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace ifem
{
  template <int dim>
  IFEMScene<dim>::IFEMScene(ParameterHandler      &prm,
                            const SceneParameters &scene,
                            const RunOptions      &options)
    : scene(scene)
    , options(options)
    , mpi_communicator(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
  {
    for (auto [grid, name] : {std::make_pair(&fluid_grid, "Fluid grid"),
                              std::make_pair(&solid_grid, "Solid grid")})
      {
        prm.enter_subsection(name);
        grid->section = name;
        grid->parse_parameters(prm);
        prm.leave_subsection();
      }
    fluid_parameters.parse_parameters(prm);
    boundary_conditions.parse_parameters(prm);
    material_parameters.parse_parameters(prm);
    solid_parameters.parse_parameters<dim>(prm);
    coupling_parameters.parse_parameters(prm);
    ifem_parameters.parse_parameters(prm);
    IFEM_CHECK_INPUT(fluid_parameters.time_scheme != fluid::TimeScheme::steady,
                     "Fluid/Time scheme: an IFEM scene moves in time (not 'steady')");
    IFEM_CHECK_INPUT(solid_parameters.fixed_boundary_ids.empty() ||
                       ifem_parameters.tether_frequency > 0,
                     "IFEM/Tether frequency: must be positive, since Solid/Fixed boundary "
                     "ids names nodes to hold");
  }



  template <int dim>
  void
  IFEMScene<dim>::run()
  {
    run_timed(mpi_communicator, pcout, options.print_timing, [&](TimerOutput &timer) {
      run(timer);
    });
  }



  namespace
  {
    /** min and max over the ranks' locally owned cells of the node spacing h / degree. */
    template <int dim, typename Tria>
    std::pair<double, double>
    node_spacing_range(const Tria &tria, const unsigned int degree, const MPI_Comm comm)
    {
      double lo = std::numeric_limits<double>::max(), hi = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const double h = cell->minimum_vertex_distance() / degree;
            lo             = std::min(lo, h);
            hi             = std::max(hi, h);
          }
      return {Utilities::MPI::min(lo, comm), Utilities::MPI::max(hi, comm)};
    }
  } // namespace



  template <int dim>
  void
  IFEMScene<dim>::run(TimerOutput &timer)
  {
    Timer wall_clock;

    // the fluid
    parallel::distributed::Triangulation<dim> triangulation(mpi_communicator);
    fluid_grid.create(triangulation);
    boundary_conditions.set_time(scene.start_time);
    fluid::NavierStokes<dim> fluid(triangulation, fluid_parameters, boundary_conditions, timer);
    fluid.setup(scene.start_time);
    apply_initial_velocity(fluid, fluid_parameters, boundary_conditions, scene.start_time);
    pcout << describe_fluid(fluid, fluid_parameters, triangulation, boundary_conditions, "Fluid");

    // the solid
    std::unique_ptr<solid::LagrangianSolid<dim>> solid_ptr;
    {
      TimerOutput::Scope scope(timer, "solid: setup");
      solid_ptr = std::make_unique<solid::LagrangianSolid<dim>>(solid_grid,
                                                                material_parameters,
                                                                solid_parameters.degree,
                                                                mpi_communicator);
    }
    solid::LagrangianSolid<dim> &solid = *solid_ptr;
    const auto                   M     = solid.get_material().p_wave_modulus();
    pcout << "Solid: " << solid.get_triangulation().n_active_cells() << " cells, "
          << solid.n_nodes() << " nodes, " << solid.n_dofs() << " DoFs, Q"
          << solid_parameters.degree << ", " << solid.get_material().name()
          << ", rho_s = " << solid.density() << ", p-wave modulus M = " << M << "\n";

    typename IFEMSolver<dim>::Physics physics;
    physics.fluid_density   = fluid_parameters.density;
    physics.fluid_viscosity = fluid_parameters.viscosity;
    physics.gravity         = solid_parameters.gravity;
    if (!solid_parameters.fixed_boundary_ids.empty())
      physics.tethered_nodes =
        solid.boundary_nodes(solid_parameters.fixed_boundary_ids, "Solid/Fixed boundary ids");

    // the coupling
    std::unique_ptr<coupling::CouplingOperator<dim>> coupling_ptr;
    {
      TimerOutput::Scope scope(timer, "ifem: set-up");
      coupling_ptr = std::make_unique<coupling::CouplingOperator<dim>>(
        fluid.get_dof_handler(),
        fluid.get_mapping(),
        coupling::create_kernel<dim>(coupling_parameters, fluid.get_fe().base_element(0)));
    }
    coupling::CouplingOperator<dim> &coupling = *coupling_ptr;

    IFEMSolver<dim> solver(fluid, solid, coupling, ifem_parameters, physics, timer);
    solver.initialise();

    // the start-up report: spacings (Remark iv), kernel support, time-step bound (Remark v)
    const unsigned int k_f = fluid_parameters.velocity_degree;
    const auto         h_f = node_spacing_range<dim>(triangulation, k_f, mpi_communicator);
    const auto         h_s = node_spacing_range<dim>(solid.get_triangulation(),
                                             solid_parameters.degree,
                                             mpi_communicator);
    {
      double support = 0;
      for (const auto &cell : fluid.get_dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto reach = coupling.get_nodes().reach(cell->active_cell_index());
            const auto box   = cell->bounding_box();
            for (unsigned int d = 0; d < dim; ++d)
              support = std::max(support, 2 * reach[d] / (box.side_length(d) / k_f));
          }
      support = Utilities::MPI::max(support, mpi_communicator);
      std::ostringstream line;
      line << "Coupling: kernel " << coupling.get_kernel().name() << ", " << coupling.n_points()
           << " solid points (the solid's nodes), " << coupling.n_nonzeros()
           << " weights; support ";
      if (coupling_parameters.kernel == "fe")
        line << "the " << k_f + 1 << " nodes per direction of the cell holding the point";
      else
        line << std::setprecision(3) << support << " fluid node spacings per direction";
      pcout << line.str() << "\n";
    }
    const double ratio = h_f.first / h_s.first;
    pcout << "  node spacing: fluid " << std::setprecision(4) << h_f.first << " ... "
          << h_f.second << ", solid " << h_s.first << " ... " << h_s.second
          << "; fluid/solid = " << std::setprecision(3) << ratio
          << " (Remark iv: about 2; below 1 the fluid may leak through the solid)\n";

    const double dt        = scene.time_step;
    const double dt_solid  = ifem_parameters.time_step_bound_constant * h_s.first *
                            std::sqrt(solid.density() / M);
    double       dt_bound  = dt_solid;
    const double omega     = ifem_parameters.tether_frequency;
    const double zeta      = ifem_parameters.tether_damping_ratio;
    const bool   tethered  = !physics.tethered_nodes.empty();
    const double dt_tether = tethered ? 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta) : 0;
    pcout << "  explicit-coupling bound (Remark v): dt < " << std::setprecision(3)
          << ifem_parameters.time_step_bound_constant << " h_s sqrt(rho_s/M) = " << dt_solid;
    if (tethered)
      {
        pcout << "; " << physics.tethered_nodes.size()
              << " tethered nodes, omega = " << omega << ", zeta = " << zeta
              << ": dt < " << dt_tether;
        dt_bound = std::min(dt_bound, dt_tether);
      }
    pcout << "; dt = " << dt << "\n";
    if (dt > dt_bound)
      pcout << "  WARNING: the time step is " << std::setprecision(3) << dt / dt_bound
            << " times the estimated bound: the explicit coupling may be unstable\n";
    if (!physics.gravity.empty())
      pcout << "  gravity on the solid's excess mass (1 - rho/rho_s) m: (" << [&]() {
        std::ostringstream g;
        for (unsigned int d = 0; d < dim; ++d)
          g << (d ? ", " : "") << physics.gravity[d];
        return g.str();
      }() << ")\n";
    pcout << "  artificial-fluid viscous stress: "
          << (ifem_parameters.artificial_fluid_viscous_stress ? "subtracted" : "not subtracted")
          << "\n";

    // quantities of interest
    std::vector<unsigned int> tracked;
    for (const auto &p : solid_parameters.tracked_points)
      {
        Point<dim> X;
        for (unsigned int d = 0; d < dim; ++d)
          X[d] = p[d];
        tracked.push_back(solid.node_at(X, "Solid/Tracked points"));
      }
    const Vector<double> &mass = solver.lumped_mass();
    double                total_mass_per_component = 0;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      total_mass_per_component += mass[solid.node_dofs(n)[0]];
    const double initial_volume = solid.current_volume();

    std::vector<std::string> columns = {"time"};
    for (unsigned int d = 0; d < dim; ++d)
      columns.push_back(std::string("centroid_") + "xyz"[d]);
    for (unsigned int d = 0; d < dim; ++d)
      columns.push_back(std::string("centroid_v") + "xyz"[d]);
    columns.push_back(dim == 2 ? "area" : "volume");
    for (unsigned int i = 0; i < tracked.size(); ++i)
      {
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back(std::string("xyz"[d], 1) + "(" + std::to_string(i) + ")");
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back(std::string("v") + "xyz"[d] + "(" + std::to_string(i) + ")");
      }
    if (ifem_parameters.check_power_identity)
      {
        columns.push_back("power_solid");
        columns.push_back("power_fluid");
      }

    const std::string  &dir     = scene.output_directory;
    const bool          is_root = Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
    // a restart continues from the checkpoint: the solver's state and the output series
    const std::string checkpoint_file = dir + "/checkpoint.bin";
    const std::array<std::string, 3> series_names = {scene.output_name, "solid", "particles"};
    const std::array<std::string, 3> series_fields = {"fluid", "solid", "particles"};
    auto                             written_series = [&](const std::string &prefix) {
      std::string list;
      for (unsigned int i = 0; i < 3; ++i)
        if (scene.output_fields.count(series_fields[i]))
          list += " " + prefix + series_names[i] +
                  (scene.xdmf_output && i < 2 ? ".xdmf" : ".pvd");
      return list;
    };
    const std::vector<double>        signature    = {
      double(Utilities::MPI::n_mpi_processes(mpi_communicator)),
      double(fluid.n_dofs()),
      double(solid.n_dofs()),
      dt,
      scene.start_time};
    unsigned int       first_step = 1;
    io::CheckpointData resumed;
    if (scene.resume)
      {
        resumed                    = io::CheckpointData::read(checkpoint_file, mpi_communicator);
        const auto &then = resumed.array("scene/signature");
        auto describe = [](const std::vector<double> &v) {
          std::ostringstream d;
          d << int(v[0]) << " MPI ranks, " << int(v[1]) << " fluid and " << int(v[2])
            << " solid DoFs, dt = " << v[3] << ", start time " << v[4];
          return d.str();
        };
        IFEM_CHECK_INPUT(then == signature,
                         "Checkpoint/Resume: " + checkpoint_file +
                           " was written by another scene (" + describe(then) +
                           "; this one: " + describe(signature) +
                           "): resume with the same scene, meshes, time step and number of "
                           "ranks");
        solver.load(resumed);
        first_step = static_cast<unsigned int>(resumed.array("scene/step")[0]) + 1;
        pcout << "  resumed from " << checkpoint_file << " at step " << first_step - 1
              << ", t = " << std::setprecision(6) << solver.time() << "\n";
      }

    io::CSVTable        csv(dir + "/solid_quantities.csv",
                     columns,
                     is_root,
                     scene.resume ? solver.time() : std::numeric_limits<double>::quiet_NaN());
    std::vector<double> qoi;
    auto                compute_qoi = [&]() {
      TimerOutput::Scope scope(timer, "ifem: quantities of interest");
      Tensor<1, dim>     x_c, v_c;
      for (unsigned int n = 0; n < solid.n_nodes(); ++n)
        {
          const auto  x = solid.current_node(n);
          const auto &d = solid.node_dofs(n);
          for (unsigned int c = 0; c < dim; ++c)
            {
              x_c[c] += mass[d[c]] * x[c];
              v_c[c] += mass[d[c]] * solid.velocity[d[c]];
            }
        }
      x_c /= total_mass_per_component;
      v_c /= total_mass_per_component;
      qoi = {solver.time()};
      for (unsigned int c = 0; c < dim; ++c)
        qoi.push_back(x_c[c]);
      for (unsigned int c = 0; c < dim; ++c)
        qoi.push_back(v_c[c]);
      qoi.push_back(solid.current_volume());
      for (const auto n : tracked)
        {
          const auto x = solid.current_node(n);
          for (unsigned int c = 0; c < dim; ++c)
            qoi.push_back(x[c]);
          for (unsigned int c = 0; c < dim; ++c)
            qoi.push_back(solid.velocity[solid.node_dofs(n)[c]]);
        }
      if (ifem_parameters.check_power_identity)
        {
          qoi.push_back(solver.power().first);
          qoi.push_back(solver.power().second);
        }
    };
    auto record = [&]() {
      compute_qoi();
      csv.add_row(qoi);
    };

    // output series
    const auto &fields = scene.output_fields;
    const auto format = scene.xdmf_output ? io::OutputSeries::Format::xdmf :
                                            io::OutputSeries::Format::vtu;
    io::OutputSeries fluid_series(dir, scene.output_name, mpi_communicator, format);
    io::OutputSeries solid_series(dir, "solid", mpi_communicator, format);
    io::OutputSeries particle_series(dir, "particles", mpi_communicator);
    const std::array<io::OutputSeries *, 3> all_series = {&fluid_series,
                                                          &solid_series,
                                                          &particle_series};
    if (scene.resume)
      for (unsigned int i = 0; i < 3; ++i)
        {
          const auto it = resumed.texts.find("series/" + series_names[i]);
          IFEM_CHECK_INPUT(it != resumed.texts.end(),
                           "Checkpoint/Resume: the checkpoint has no output series '" +
                             series_names[i] + "'");
          all_series[i]->restore_state(it->second);
        }
    auto write_checkpoint = [&](const unsigned int step) {
      TimerOutput::Scope scope(timer, "output: checkpoint");
      io::CheckpointData data;
      data.arrays["scene/signature"] = signature;
      data.arrays["scene/step"]      = {double(step)};
      solver.save(data);
      for (unsigned int i = 0; i < 3; ++i)
        data.texts["series/" + series_names[i]] = all_series[i]->save_state();
      data.write(checkpoint_file, mpi_communicator);
    };
    auto             write_output = [&]() {
      if (scene.output_interval == 0)
        return;
      TimerOutput::Scope scope(timer, "output: VTU");
      const double       t = solver.time();
      if (fields.count("fluid"))
        {
          DataOut<dim> data_out;
          data_out.attach_dof_handler(fluid.get_dof_handler());
          fluid.attach_output(data_out);
          data_out.build_patches(fluid.get_mapping(),
                                 scene.subdivisions ? scene.subdivisions : k_f,
                                 DataOut<dim>::curved_inner_cells);
          fluid_series.write(data_out, t);
        }
      if (fields.count("solid"))
        {
          DataOut<dim> data_out;
          data_out.attach_dof_handler(solid.get_dof_handler());
          solid.attach_output(data_out);
          const auto mapping = solid.deformed_mapping();
          data_out.build_patches(*mapping,
                                 scene.subdivisions ? scene.subdivisions :
                                                      solid_parameters.degree,
                                 DataOut<dim>::curved_inner_cells);
          solid_series.write(data_out, t);
        }
      if (fields.count("particles"))
        coupling.write_particles(particle_series,
                                 t,
                                 solver.point_velocity(),
                                 solver.point_force());
    };

    auto print_state = [&](const std::string &prefix) {
      pcout << prefix << "centroid (";
      for (unsigned int c = 0; c < dim; ++c)
        pcout << (c ? ", " : "") << std::setprecision(6) << qoi[1 + c];
      pcout << "), velocity (";
      for (unsigned int c = 0; c < dim; ++c)
        pcout << (c ? ", " : "") << std::setprecision(6) << qoi[1 + dim + c];
      pcout << "), " << (dim == 2 ? "area" : "volume") << " change " << std::scientific
            << std::setprecision(3) << qoi[1 + 2 * dim] / initial_volume - 1
            << std::defaultfloat << "\n";
      for (unsigned int i = 0; i < tracked.size(); ++i)
        {
          const unsigned int first = 2 + 2 * dim + 2 * dim * i;
          pcout << prefix << "point " << i << " (" << solid.reference_node(tracked[i])
                << "): x = (";
          for (unsigned int c = 0; c < dim; ++c)
            pcout << (c ? ", " : "") << std::setprecision(6) << qoi[first + c];
          pcout << "), v = (";
          for (unsigned int c = 0; c < dim; ++c)
            pcout << (c ? ", " : "") << std::setprecision(6) << qoi[first + dim + c];
          pcout << ")\n";
        }
    };

    const unsigned int n_steps = static_cast<unsigned int>(
      std::ceil((scene.end_time - scene.start_time) / dt - 1e-9));
    auto time_label = [](const double t) {
      std::ostringstream s;
      s << "  t = " << std::setprecision(6) << t << ": ";
      return s.str();
    };
    if (scene.resume)
      compute_qoi();
    else
      {
        record();
        write_output();
      }
    print_state(time_label(solver.time()));
    double max_power_mismatch = 0;
    try
      {
        for (unsigned int step = first_step; step <= n_steps; ++step)
          {
            const double remaining = scene.end_time - solver.time();
            const double used_dt =
              (step == n_steps && std::abs(remaining - dt) > 1e-9 * dt) ? remaining : dt;
            solver.advance(used_dt);
            record();
            if (ifem_parameters.check_power_identity)
              {
                const auto [p_s, p_f] = solver.power();
                max_power_mismatch =
                  std::max(max_power_mismatch,
                           std::abs(p_s - p_f) / std::max(std::abs(p_s), 1e-300));
              }
            if (scene.progress_interval &&
                (step % scene.progress_interval == 0 || step == n_steps))
              {
                pcout << "  step " << std::setw(6) << step << "  t = " << std::scientific
                      << std::setprecision(4) << solver.time() << "  CFL = " << std::fixed
                      << std::setprecision(3) << fluid.cfl_number(used_dt) << std::scientific
                      << "  centroid v = (";
                for (unsigned int c = 0; c < dim; ++c)
                  pcout << (c ? ", " : "") << std::setprecision(4) << qoi[1 + dim + c];
                pcout << ")  " << (dim == 2 ? "area" : "volume")
                      << " change = " << std::setprecision(2)
                      << qoi[1 + 2 * dim] / initial_volume - 1 << std::defaultfloat;
                if (options.print_timing)
                  pcout << "  wall = " << std::fixed << std::setprecision(1)
                        << wall_clock.wall_time() << " s" << std::defaultfloat;
                pcout << std::endl;
              }
            if (scene.output_interval && (step % scene.output_interval == 0 || step == n_steps))
              write_output();
            if (scene.checkpoint_interval &&
                (step % scene.checkpoint_interval == 0 || step == n_steps))
              write_checkpoint(step);
          }
      }
    catch (const RunAborted &)
      {
        // the solver went back to the state of the failed step's start
        record();
        write_output();
        pcout << "  run stopped after t = " << std::setprecision(6) << solver.time();
        if (scene.output_interval && !fields.empty())
          {
            pcout << "; the last good state is the last record of"
                  << written_series(dir + "/");
          }
        pcout << std::endl;
        throw;
      }

    print_state(time_label(solver.time()));
    if (scene.output_interval)
      {
        pcout << "  output in " << dir << ":" << written_series("") << " ("
              << std::max({fluid_series.size(), solid_series.size(), particle_series.size()})
              << " records each), solid_quantities.csv\n";
      }
    if (ifem_parameters.check_power_identity)
      pcout << "  power identity: max |F.v_s - b.v| / |F.v_s| over the steps = "
            << std::scientific << std::setprecision(1) << max_power_mismatch
            << std::defaultfloat << "\n";
    if (options.print_timing)
      pcout << "  wall time " << std::fixed << std::setprecision(2) << wall_clock.wall_time()
            << " s, " << std::setprecision(2) << 1e3 * wall_clock.wall_time() / n_steps
            << " ms per step" << std::defaultfloat << "\n";
  }



  template class IFEMScene<2>;
  template class IFEMScene<3>;
} // namespace ifem
