#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <ifem/base/input_error.h>
#include <ifem/base/step_agreement.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/explicit_coupling_bound.h>
#include <ifem/ifem/sign_flip_eigenvalue.h>
#include <ifem/fluid/fluid_setup.h>
#include <ifem/app/ifem_scene.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/solid_quantities.h>
#include <ifem/app/timed_run.h>
#include <ifem/io/checkpoint.h>
#include <ifem/io/csv_table.h>
#include <ifem/io/output_series.h>
#include <ifem/solid/lagrangian_solid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace ifem
{
  namespace app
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

      /**
       * 1 on the DoFs of the fluid's boundary faces (where the velocity is usually
       * prescribed), 0 elsewhere; ghosted over the coupling's nodes. Collective.
       */
      template <int dim>
      TrilinosWrappers::MPI::Vector
      boundary_marks(const fluid::NavierStokes<dim>        &fluid,
                     const coupling::CouplingOperator<dim> &coupling)
      {
        const auto                          &dof_handler = fluid.get_dof_handler();
        const MPI_Comm                       comm        = dof_handler.get_communicator();
        std::vector<types::global_dof_index> face_dofs(dof_handler.get_fe().n_dofs_per_face());
        std::vector<types::global_dof_index> marked;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                {
                  face->get_dof_indices(face_dofs);
                  marked.insert(marked.end(), face_dofs.begin(), face_dofs.end());
                }
        std::sort(marked.begin(), marked.end());
        marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
        TrilinosWrappers::MPI::Vector marks(fluid.locally_owned_dofs_set(), comm);
        marks.add(marked, std::vector<double>(marked.size(), 1.));
        marks.compress(VectorOperation::add);
        TrilinosWrappers::MPI::Vector ghosted(fluid.locally_owned_dofs_set(),
                                              coupling.get_nodes().relevant_dofs(),
                                              comm);
        ghosted = marks;
        return ghosted;
      }

      /** The number of solid points whose kernel reaches a node with @p marks > 0. Collective.
       */
      template <int dim>
      unsigned int
      points_reaching_boundary(const coupling::CouplingOperator<dim> &coupling,
                               const TrilinosWrappers::MPI::Vector   &marks)
      {
        const auto  &node_dofs = coupling.get_nodes().dofs;
        unsigned int count     = 0;
        for (unsigned int r = 0; r < coupling.n_local_rows(); ++r)
          for (const auto &[node, phi] : coupling.local_row(r))
            if (marks[node_dofs[node][0]] > 0)
              {
                ++count;
                break;
              }
        return Utilities::MPI::sum(count, marks.get_mpi_communicator());
      }

      /**
       * The start-up lines of the coupling: the kernel and its support in fluid node
       * spacings, the node spacings @p h_f and @p h_s (min, max) of fluid and solid and their
       * ratio (Remark iv), the number of solid points reaching the boundary, and the
       * estimated bounds of the explicit coupling (doc/stability.md) against @p dt.
       */
      template <int dim>
      void
      report_coupling(ConditionalOStream                      &pcout,
                      const std::pair<double, double>         &h_f,
                      const std::pair<double, double>         &h_s,
                      const unsigned int                       k_f,
                      const coupling::CouplingOperator<dim>   &coupling,
                      const bool                               fe_kernel,
                      const double                             support,
                      const unsigned int                       near_boundary,
                      const typename IFEMSolver<dim>::Physics &physics,
                      const IFEMParameters                    &parameters,
                      const ExplicitCouplingBound             &bound,
                      const bool                               bdf2,
                      const double                             dt,
                      const double                             duration)
      {
        const std::size_t n_weights = coupling.n_nonzeros();

        std::ostringstream out;
        out << "Coupling: kernel " << coupling.get_kernel().name() << ", "
            << coupling.n_points() << " solid points (the solid's nodes), " << n_weights
            << " weights; support ";
        if (fe_kernel)
          out << "the " << k_f + 1 << " nodes per direction of the cell holding the point\n";
        else
          out << std::setprecision(3) << support << " fluid node spacings per direction\n";
        out << "  node spacing: fluid " << std::setprecision(4) << h_f.first << " ... "
            << h_f.second << ", solid " << h_s.first << " ... " << h_s.second
            << "; fluid/solid = " << std::setprecision(3) << h_f.first / h_s.first
            << " (Remark iv: about 2; below 1 the fluid may leak through the solid)\n";
        if (near_boundary > 0)
          out << "  " << near_boundary
              << " solid points have fluid boundary nodes in their kernel's support: their "
                 "velocity includes the boundary's prescribed one (near a moving wall the "
                 "solid is dragged along, doc/stability.md)\n";

        out << "  explicit-coupling bound: dt < " << std::setprecision(3) << bound.time_step()
            << " (elastic: " << parameters.time_step_bound_constant
            << " (a/2)^2 h_f sqrt(rho/M) = " << bound.elastic << ", a = " << bound.half_width
            << ", h_f = " << bound.fluid_spacing;
        if (!physics.tethered_nodes.empty())
          out << "; " << physics.tethered_nodes.size()
              << " tethered nodes, omega = " << parameters.tether_frequency
              << ", zeta = " << parameters.tether_damping_ratio << ": " << bound.tether;
        out << "); dt = " << dt << (parameters.time_step_from_bound ? " (from the bound)" : "")
            << "\n";
        out << "  explicit-coupling sign-flip eigenvalue: lambda = " << std::setprecision(3)
            << bound.sign_flip.ratio << " at this dt, limit " << bound.sign_flip_limit
            << " (Phi^T (M_e + dt^2 K/4) Phi w = lambda (" << (bdf2 ? 2 : 1)
            << " rho M + dt mu A/2) w, " << (bdf2 ? "bdf2" : "backward Euler")
            << "); spread excess density max rho_e / rho = " << bound.excess_density_ratio
            << "\n";
        if (!bound.sign_flip_stable())
          out << "    its parts: excess inertia alone (G = M_e) "
              << bound.sign_flip_inertia.ratio << ", elasticity alone (G = dt^2 K/4) "
              << bound.sign_flip_elastic.ratio << "\n";
        const bool semi_implicit = parameters.scheme == IFEMParameters::Scheme::semi_implicit;
        if (semi_implicit)
          {
            out << "  coupling scheme: semi-implicit (Phi^T ((1 - rho/rho_s) M/dt + dt K) Phi "
                   "in the fluid's matrix; ";
            if (parameters.semi_implicit_solve.capacitance)
              out << "solved with the capacitance matrix once the fluid's matrix stays, before "
                     "that ";
            out << "GMRES to " << parameters.semi_implicit_solve.relative_tolerance
                << " preconditioned by its factorisation, renewed ";
            if (parameters.semi_implicit_solve.refactorisation_iterations > 0)
              out << "after more than "
                  << parameters.semi_implicit_solve.refactorisation_iterations << " iterations";
            else
              out << "when the extra iterations cost as much as a factorisation";
            out << "): the bounds above are the explicit coupling's\n";
          }
        else
          {
            out << "  coupling scheme: explicit\n";
            if (!bound.sign_flip_stable())
              out << "  WARNING: the sign-flip eigenvalue is above its limit: the explicit "
                     "coupling is unstable at this time step\n";
            if (dt > bound.tether)
              out << "  WARNING: the time step is " << std::setprecision(3) << dt / bound.tether
                  << " times the tethers' bound: the tethers are unstable\n";
            else if (dt > bound.elastic && bound.sign_flip_stable())
              out << "  note: the time step is " << std::setprecision(3) << dt / bound.elastic
                  << " times the elastic formula's bound, but the sign-flip eigenvalue (what "
                     "the guard judges by) is below its limit\n";
            if (bdf2)
              {
                // |z| = 1 + 0.75 (omega dt)^2 per step for an undamped mode, omega = 2 / bound;
                // the fluid's viscosity damps a mode of the kernel's width (a h_f) at about
                // mu / rho (pi / (a h_f))^2
                const double growth  = 0.75 * 4 * dt / (bound.elastic * bound.elastic);
                const double width   = bound.half_width * bound.fluid_spacing;
                const double damping = physics.fluid_viscosity / physics.fluid_density *
                                       (numbers::PI / width) * (numbers::PI / width);
                out << "  note: with bdf2 in the fluid the explicit coupling lets undamped "
                       "elastic modes grow, here at up to "
                    << std::setprecision(3) << growth
                    << " per unit time; the fluid's viscosity "
                    << "damps modes of the kernel's width at about " << damping;
                if (damping > growth)
                  out << ", faster: no growth expected (doc/stability.md)\n";
                else
                  out << ": they may grow by up to " << (growth - damping) * duration
                      << " e-folds over the run (backward Euler has no such growth; "
                         "doc/stability.md)\n";
              }
          }
        if (!physics.gravity.empty())
          {
            out << "  gravity on the solid's excess mass (1 - rho/rho_s) m: (";
            for (unsigned int d = 0; d < dim; ++d)
              out << (d ? ", " : "") << physics.gravity[d];
            out << ")\n";
          }
        out << "  artificial-fluid viscous stress: "
            << (parameters.artificial_fluid_viscous_stress ? "subtracted" : "not subtracted")
            << "\n";
        pcout << out.str();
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
      fluid::NavierStokes<dim> fluid(triangulation,
                                     fluid_parameters,
                                     boundary_conditions,
                                     timer);
      fluid.setup(scene.start_time);
      fluid::apply_initial_velocity(fluid,
                                    fluid_parameters,
                                    boundary_conditions,
                                    scene.start_time);
      // After an impulsive start the semi-implicit coupling's first step holds the solid's
      // whole response to the jump; BDF2's history must not reach across it (doc/fluid.md:
      // otherwise 0.5-1 % off the explicit coupling as dt -> 0 on the leaflet). The explicit
      // coupling's first step carries the solid with the fluid (its force lags a step), a
      // jump the pressure absorbs: BDF2 from the second step.
      if (ifem_parameters.scheme == IFEMParameters::Scheme::semi_implicit)
        fluid.set_impulsive_start_steps(2);
      pcout << fluid::describe_fluid(
        fluid, fluid_parameters, triangulation, boundary_conditions, "Fluid");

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
      pcout << "Solid: " << solid.get_triangulation().n_active_cells() << " cells, "
            << solid.n_nodes() << " nodes, " << solid.n_dofs() << " DoFs, Q"
            << solid_parameters.degree << ", " << solid.get_material().name()
            << ", rho_s = " << solid.density()
            << ", p-wave modulus M = " << solid.get_material().p_wave_modulus() << "\n";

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

      const unsigned int k_f       = fluid_parameters.velocity_degree;
      const bool         fe_kernel = coupling_parameters.kernel == "fe";
      const bool         bdf2      = fluid_parameters.time_scheme == fluid::TimeScheme::bdf2;
      const bool         explicit_coupling =
        ifem_parameters.scheme == IFEMParameters::Scheme::explicit_force;
      const auto            h_f = node_spacing_range<dim>(triangulation, k_f, mpi_communicator);
      const auto            h_s = node_spacing_range<dim>(solid.get_triangulation(),
                                               solid_parameters.degree,
                                               mpi_communicator);
      const auto            marks = boundary_marks(fluid, coupling);
      ExplicitCouplingBound bound =
        estimate_explicit_coupling_bound(fluid,
                                         h_f.first,
                                         fluid_parameters.density,
                                         solid,
                                         solver.lumped_mass(),
                                         coupling,
                                         marks,
                                         coupling.get_kernel().half_width(),
                                         ifem_parameters.time_step_bound_constant);
      if (!physics.tethered_nodes.empty())
        {
          const double omega = ifem_parameters.tether_frequency;
          const double zeta  = ifem_parameters.tether_damping_ratio;
          bound.tether       = 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
        }
      IFEM_CHECK_INPUT(!ifem_parameters.time_step_from_bound || explicit_coupling,
                       "IFEM/Time step choice: 'from bound' is for the explicit coupling; the "
                       "semi-implicit coupling has no such bound (set Time/Time step)");
      const double dt = ifem_parameters.time_step_from_bound ?
                          ifem_parameters.time_step_safety_factor * bound.time_step() :
                          scene.time_step;
      IFEM_CHECK_INPUT(std::isfinite(dt) && dt > 0,
                       "IFEM/Time step choice: the estimated bound is not a finite positive "
                       "time step here (the solid has no stiffness and no tethers); set "
                       "Time/Time step and Time step choice = given");
      {
        // the sign-flip eigenvalue at dt, with the tangent stiffness of the initial state
        TimerOutput::Scope   scope(timer, "ifem: sign-flip eigenvalue");
        SparseMatrix<double> stiffness;
        Vector<double>       internal_force;
        solid.tangent_stiffness(solid.displacement, stiffness, internal_force);
        const SignFlipEigenvalue<dim> sign_flip(fluid,
                                                coupling,
                                                fluid_parameters.density,
                                                fluid_parameters.viscosity,
                                                dt,
                                                bdf2,
                                                fluid_parameters.direct_solver_package);
        const double                  rho = fluid_parameters.density;
        const auto                   &m   = solver.lumped_mass();
        bound.sign_flip =
          sign_flip.largest(solid_mode_operator(solid, m, rho, 1, dt * dt / 4, stiffness));
        bound.sign_flip_limit = ifem_parameters.sign_flip_limit;
        if (!bound.sign_flip_stable())
          {
            bound.sign_flip_inertia =
              sign_flip.largest(solid_mode_operator(solid, m, rho, 1, 0, stiffness));
            bound.sign_flip_elastic =
              sign_flip.largest(solid_mode_operator(solid, m, rho, 0, dt * dt / 4, stiffness));
          }
      }
      report_coupling(pcout,
                      h_f,
                      h_s,
                      k_f,
                      coupling,
                      fe_kernel,
                      2 * coupling.get_kernel().half_width(),
                      points_reaching_boundary(coupling, marks),
                      physics,
                      ifem_parameters,
                      bound,
                      bdf2,
                      dt,
                      scene.end_time - scene.start_time);
      if (explicit_coupling && !ifem_parameters.allow_unstable_time_step)
        {
          std::ostringstream flip, step;
          const bool         inertia = bound.sign_flip_inertia.ratio >= bound.sign_flip_limit;
          flip << (inertia ? "Solid material/Density" : "Time/Time step")
               << ": the explicit coupling is unstable at dt = " << std::setprecision(3) << dt
               << ": the sign-flip eigenvalue lambda = " << bound.sign_flip.ratio
               << " is above IFEM/Sign-flip eigenvalue limit = " << bound.sign_flip_limit
               << " (the start-up report's line; doc/stability.md). ";
          if (inertia)
            flip << "The solid's excess inertia alone gives " << bound.sign_flip_inertia.ratio
                 << ": a smaller time step does not cure that (the fluid's viscosity damps it "
                    "less). Use IFEM/Coupling scheme = semi-implicit";
          else
            flip << "Its parts: excess inertia " << bound.sign_flip_inertia.ratio
                 << ", elasticity " << bound.sign_flip_elastic.ratio
                 << ". Use a smaller time step (IFEM/Time step choice = from bound takes "
                 << bound.elastic * ifem_parameters.time_step_safety_factor
                 << "), or IFEM/Coupling scheme = semi-implicit";
          flip << ", or IFEM/Allow unstable time step = true to run anyway";
          IFEM_CHECK_INPUT(bound.sign_flip_stable(), flip.str());
          step
            << "Time/Time step: dt = " << std::setprecision(3) << dt
            << " is above the bound of the solid's tethers " << bound.tether
            << " (2 / omega (sqrt(1 + zeta^2) - zeta); IFEM/Tether frequency). Use a smaller "
               "step, IFEM/Coupling scheme = semi-implicit, "
               "or IFEM/Allow unstable time step = true to run anyway";
          IFEM_CHECK_INPUT(dt <= bound.tether, step.str());
        }

      const SolidQuantities<dim> quantities(solid,
                                            solver.lumped_mass(),
                                            solid_parameters.tracked_points,
                                            ifem_parameters.check_power_identity);

      const std::string &dir     = scene.output_directory;
      const bool         is_root = Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
      // a restart continues from the checkpoint: the solver's state and the output series
      const std::string                checkpoint_file = dir + "/checkpoint.bin";
      const std::array<std::string, 3> series_names    = {
           {scene.output_name, "solid", "particles"}};
      const std::array<std::string, 3> series_fields  = {{"fluid", "solid", "particles"}};
      auto                             written_series = [&](const std::string &prefix) {
        std::string list;
        for (unsigned int i = 0; i < 3; ++i)
          if (scene.output_fields.count(series_fields[i]))
            list +=
              " " + prefix + series_names[i] + (scene.xdmf_output && i < 2 ? ".xdmf" : ".pvd");
        return list;
      };
      const std::vector<double> signature  = {double(Utilities::MPI::n_mpi_processes(
                                               mpi_communicator)),
                                              double(fluid.n_dofs()),
                                              double(solid.n_dofs()),
                                              dt,
                                              scene.start_time};
      unsigned int              first_step = 1;
      io::CheckpointData        resumed;
      if (scene.resume)
        {
          resumed              = io::CheckpointData::read(checkpoint_file, mpi_communicator);
          const auto &then     = resumed.array("scene/signature");
          auto        describe = [](const std::vector<double> &v) {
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

      {
        std::string names;
        for (const auto &c : quantities.columns())
          names += (names.empty() ? "" : ", ") + c;
        pcout << "  quantities of interest (solid_quantities.csv): " << names << "\n";
      }
      io::CSVTable        csv(dir + "/solid_quantities.csv",
                       quantities.columns(),
                       is_root,
                       scene.resume ? solver.time() : std::numeric_limits<double>::quiet_NaN());
      std::vector<double> qoi;
      auto                compute_qoi = [&]() {
        TimerOutput::Scope scope(timer, "ifem: quantities of interest");
        qoi = quantities.evaluate(solver.time(), solver.power());
      };
      auto record = [&]() {
        compute_qoi();
        csv.add_row(qoi);
      };

      // output series
      const auto &fields = scene.output_fields;
      const auto  format =
        scene.xdmf_output ? io::OutputSeries::Format::xdmf : io::OutputSeries::Format::vtu;
      io::OutputSeries fluid_series(dir, scene.output_name, mpi_communicator, format);
      io::OutputSeries solid_series(dir, "solid", mpi_communicator, format);
      io::OutputSeries particle_series(dir, "particles", mpi_communicator);
      const std::array<io::OutputSeries *, 3> all_series = {
        {&fluid_series, &solid_series, &particle_series}};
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
      auto write_output = [&]() {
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

      const unsigned int n_steps =
        static_cast<unsigned int>(std::ceil((scene.end_time - scene.start_time) / dt - 1e-9));
      if (scene.resume)
        compute_qoi();
      else
        {
          record();
          write_output();
        }
      quantities.print(pcout, qoi);
      double max_power_mismatch = 0, max_momentum_mismatch = 0;
      // a failed step is undone on every rank together (or, if some ranks cannot be reached,
      // the job is ended): StepAgreement
      StepAgreement agreement(mpi_communicator, scene.agreement_timeout, scene.fault_injection);
      unsigned int  last_good_step = first_step - 1;
      try
        {
          for (unsigned int step = first_step; step <= n_steps; ++step)
            {
              const double remaining = scene.end_time - solver.time();
              const double used_dt =
                (step == n_steps && std::abs(remaining - dt) > 1e-9 * dt) ? remaining : dt;
              {
                const auto         start = solver.get_state();
                std::ostringstream label;
                label << "the step to t = " << std::setprecision(6) << solver.time() + used_dt;
                agreement.run([&]() { solver.advance(used_dt); },
                              [&]() { solver.set_state(start); },
                              label.str());
              }
              last_good_step = step;
              record();
              if (ifem_parameters.check_power_identity)
                {
                  const auto [p_s, p_f] = solver.power();
                  max_power_mismatch =
                    std::max(max_power_mismatch,
                             std::abs(p_s - p_f) / std::max(std::abs(p_s), 1e-300));
                  const auto [m_s, m_f] = solver.momentum();
                  max_momentum_mismatch =
                    std::max(max_momentum_mismatch,
                             (m_s - m_f).norm() / std::max(m_s.norm(), 1e-300));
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
                        << " change = " << std::setprecision(2) << quantities.volume_change(qoi)
                        << std::defaultfloat;
                  if (options.print_timing)
                    pcout << "  wall = " << std::fixed << std::setprecision(1)
                          << wall_clock.wall_time() << " s" << std::defaultfloat;
                  pcout << std::endl;
                }
              if (scene.output_interval &&
                  (step % scene.output_interval == 0 || step == n_steps))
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
          if (scene.checkpoint_interval)
            write_checkpoint(last_good_step);
          pcout << "  run stopped after t = " << std::setprecision(6) << solver.time();
          if (scene.output_interval && !fields.empty())
            {
              pcout << "; the last good state is the last record of"
                    << written_series(dir + "/");
            }
          if (scene.checkpoint_interval)
            pcout << (scene.output_interval && !fields.empty() ? " and of " : "; it is in ")
                  << checkpoint_file;
          pcout << std::endl;
          throw;
        }

      quantities.print(pcout, qoi);
      if (scene.output_interval)
        {
          pcout << "  output in " << dir << ":" << written_series("") << " ("
                << std::max({fluid_series.size(), solid_series.size(), particle_series.size()})
                << " records each), solid_quantities.csv\n";
        }
      if (ifem_parameters.check_power_identity)
        pcout
          << "  power identity: max |F.v_s - b.v| / |F.v_s| over the steps = "
          << std::scientific << std::setprecision(1) << max_power_mismatch
          << " (b as the fluid receives it)\n"
          << "  momentum identity: max |sum_J b_J - sum_I F_I| / |sum_I F_I| over the steps = "
          << max_momentum_mismatch << std::defaultfloat << "\n";
      if (ifem_parameters.scheme == IFEMParameters::Scheme::semi_implicit &&
          options.print_timing) // the counts depend on the machine's timing
        {
          const auto &stats = fluid.added_operator_statistics();
          pcout << "  semi-implicit solves: " << stats.solves << ", GMRES iterations "
                << std::fixed << std::setprecision(2)
                << double(stats.iterations) / std::max(stats.solves, 1u) << " per solve (max "
                << stats.max_iterations << "), " << stats.factorisations
                << " factorisations of J + L (" << stats.nonzeros << " non-zeros); "
                << stats.capacitance_solves << " capacitance solves ("
                << stats.capacitance_band_solves
                << " in the fluid band's space; the last of size " << stats.capacitance_size
                << "), " << stats.capacitance_columns << " columns of J^-1" << std::defaultfloat
                << "\n";
        }
      if (options.print_timing)
        pcout << "  wall time " << std::fixed << std::setprecision(2) << wall_clock.wall_time()
              << " s, " << std::setprecision(2) << 1e3 * wall_clock.wall_time() / n_steps
              << " ms per step" << std::defaultfloat << "\n";
    }



    template class IFEMScene<2>;
    template class IFEMScene<3>;
  } // namespace app
} // namespace ifem
