#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <ifem/base/input_error.h>
#include <ifem/base/time_steps.h>
#include <ifem/base/parsed_function.h>
#include <ifem/base/step_agreement.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/explicit_coupling_bound.h>
#include <ifem/ifem/sign_flip_eigenvalue.h>
#include <ifem/fluid/fluid_setup.h>
#include <ifem/app/ifem_scene.h>
#include <ifem/ifem/body_force.h>
#include <ifem/app/scene_output.h>
#include <ifem/ifem/coupling_points.h>
#include <ifem/ifem/coupling_report.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/solid_quantities.h>
#include <ifem/app/timed_run.h>
#include <ifem/io/checkpoint.h>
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
    IFEMScene<dim>::IFEMScene(const SceneInput &input, const RunOptions &options)
      : Scene(input.scene, options)
      , fluid_grid(input.fluid_grid)
      , solid_grid(input.solid_grid)
      , fluid_parameters(input.fluid)
      , boundary_conditions(input.boundary_conditions)
      , material_parameters(input.material)
      , solid_parameters(input.solid)
      , coupling_parameters(input.coupling)
      , ifem_parameters(input.ifem)
      , mesh_adaptation(input.mesh_adaptation)
      , flow_functionals(input.flow_functionals)
    {
      IFEM_CHECK_INPUT(!flow_functionals.immersed_body_force ||
                         (flow_functionals.reference_velocity > 0 &&
                          flow_functionals.reference_length > 0),
                       "Flow functionals/Reference velocity and Reference length must be "
                       "positive with Immersed body force = true");
      IFEM_CHECK_INPUT(fluid_parameters.time_scheme != fluid::TimeScheme::steady,
                       "Fluid/Time scheme: an IFEM scene moves in time (not 'steady')");
      IFEM_CHECK_INPUT(solid_parameters.fixed_boundary_ids.empty() ||
                         ifem_parameters.tether_frequency > 0,
                       "IFEM/Tether frequency: must be positive, since Solid/Fixed boundary "
                       "ids names nodes to hold");
      IFEM_CHECK_INPUT(scene.refine_on_resume.empty() || !mesh_adaptation.enabled(),
                       "Checkpoint/Refine fluid on resume: only for a fixed fluid grid (the "
                       "mesh adaptation's criterion decides the adapted mesh's cells); use "
                       "Mesh adaptation/Levels = 0, or more Levels instead");
      IFEM_CHECK_INPUT(scene.refine_on_resume.empty() || !ifem_parameters.time_step_from_bound,
                       "Checkpoint/Refine fluid on resume: the explicit coupling's bound "
                       "changes with the refinement; give the time step (IFEM/Time step "
                       "choice = given, Time/Time step, with Checkpoint/Allow another time "
                       "step if it is not the checkpoint's)");
      IFEM_CHECK_INPUT(scene.refine_solid_on_resume <= solid_grid.initial_refinements,
                       "Checkpoint/Refine solid on resume = " +
                         std::to_string(scene.refine_solid_on_resume) +
                         ": more than Solid grid/Initial global refinements = " +
                         std::to_string(solid_grid.initial_refinements) +
                         " (the checkpoint's solid has that many fewer refinements than "
                         "this scene's)");
      IFEM_CHECK_INPUT(scene.refine_solid_on_resume == 0 || solid_grid.local_refinement.empty(),
                       "Checkpoint/Refine solid on resume: not with Solid grid/Local "
                       "refinement (a coarser grid refined globally would not be this "
                       "scene's solid)");
      if (mesh_adaptation.enabled())
        {
          IFEM_CHECK_INPUT(fluid_grid.local_refinement.empty(),
                           "Mesh adaptation/Levels: the mesh adaptation starts from a "
                           "uniformly refined fluid grid; remove Fluid grid/Local refinement "
                           "(the adaptation refines around the solid itself)");
          IFEM_CHECK_INPUT(coupling_parameters.kernel != "peskin",
                           "Mesh adaptation/Levels: the peskin kernel needs a uniform fluid "
                           "grid; use Coupling/Kernel = rkpm or fe on an adapted mesh");
        }
    }



    namespace
    {
      /**
       * The solid's area or volume, mass-weighted centroid, momentum and the sum of the
       * nodal force @p force, as a line: the quantities a transfer onto a finer solid keeps.
       */
      template <int dim>
      std::string
      describe_solid_state(const solid::LagrangianSolid<dim> &solid,
                           const Vector<double>              &force)
      {
        const Vector<double> mass = solid.lumped_mass();
        Tensor<1, dim>       centroid, momentum, force_sum, mass_sum;
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          for (unsigned int c = 0; c < dim; ++c)
            {
              const auto d = solid.node_dofs(n)[c];
              mass_sum[c] += mass[d];
              centroid[c] += mass[d] * (solid.reference_node(n)[c] + solid.displacement[d]);
              momentum[c] += mass[d] * solid.velocity[d];
              force_sum[c] += force[d];
            }
        std::ostringstream line;
        line << std::setprecision(10) << (dim == 2 ? "area " : "volume ")
             << solid.current_volume() << ", centroid (";
        for (unsigned int c = 0; c < dim; ++c)
          line << (c ? ", " : "") << centroid[c] / mass_sum[c];
        line << "), momentum (";
        for (unsigned int c = 0; c < dim; ++c)
          line << (c ? ", " : "") << momentum[c];
        line << "), force sum (";
        for (unsigned int c = 0; c < dim; ++c)
          line << (c ? ", " : "") << force_sum[c];
        line << ")";
        return line.str();
      }
    } // namespace



    template <int dim>
    void
    IFEMScene<dim>::run()
    {
      timed([&](TimerOutput &timer) { run(timer); });
    }



    /**
     * The objects of one run, in the order they are built (each refers to those before it)
     * and destroyed in reverse.
     */
    template <int dim>
    struct IFEMScene<dim>::Model
    {
      explicit Model(const MPI_Comm comm)
        : triangulation(comm)
      {
      }

      parallel::distributed::Triangulation<dim>        triangulation;
      std::unique_ptr<fluid::NavierStokes<dim>>        fluid;
      std::unique_ptr<solid::LagrangianSolid<dim>>     solid;
      typename IFEMSolver<dim>::Physics                physics;
      std::unique_ptr<coupling::CouplingOperator<dim>> coupling;
      std::unique_ptr<SolidFollowingRefinement<dim>>   refinement; ///< Mesh adaptation
      QuadratureCouplingPoints<dim>    coupling_points; ///< Coupling/Points = quadrature
      std::pair<double, double>        point_spacing;   ///< the fluid spacings they are for
      std::unique_ptr<IFEMSolver<dim>> solver;
    };



    template <int dim>
    void
    IFEMScene<dim>::run(TimerOutput &timer)
    {
      Timer wall_clock;
      Model model(mpi_communicator);
      build(model, timer);
      const double dt = choose_time_step(model, timer);
      run_steps(model, dt, wall_clock, timer);
    }



    template <int dim>
    void
    IFEMScene<dim>::build(Model &model, TimerOutput &timer)
    {
      // the fluid
      fluid_grid.create(model.triangulation);
      boundary_conditions.set_time(scene.start_time);
      model.fluid = std::make_unique<fluid::NavierStokes<dim>>(model.triangulation,
                                                               fluid_parameters,
                                                               boundary_conditions,
                                                               timer);
      fluid::NavierStokes<dim> &fluid = *model.fluid;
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
        fluid, fluid_parameters, model.triangulation, boundary_conditions, "Fluid");

      // the solid
      {
        TimerOutput::Scope scope(timer, "solid: setup");
        model.solid = std::make_unique<solid::LagrangianSolid<dim>>(solid_grid,
                                                                    material_parameters,
                                                                    solid_parameters.degree,
                                                                    mpi_communicator);
      }
      solid::LagrangianSolid<dim> &solid = *model.solid;
      pcout << "Solid: " << solid.get_triangulation().n_active_cells() << " cells, "
            << solid.n_nodes() << " nodes, " << solid.n_dofs() << " DoFs, Q"
            << solid_parameters.degree << ", " << solid.get_material().name()
            << ", rho_s = " << solid.density()
            << ", p-wave modulus M = " << solid.get_material().p_wave_modulus() << "\n";

      auto &physics           = model.physics;
      physics.fluid_density   = fluid_parameters.density;
      physics.fluid_viscosity = fluid_parameters.viscosity;
      physics.gravity         = solid_parameters.gravity;
      if (!solid_parameters.fixed_boundary_ids.empty())
        physics.tethered_nodes =
          solid.boundary_nodes(solid_parameters.fixed_boundary_ids, "Solid/Fixed boundary ids");

      // the coupling
      {
        TimerOutput::Scope scope(timer, "ifem: set-up");
        model.coupling = std::make_unique<coupling::CouplingOperator<dim>>(
          fluid.get_dof_handler(),
          fluid.get_mapping(),
          coupling::create_kernel<dim>(coupling_parameters, fluid.get_fe().base_element(0)));
      }

      if (mesh_adaptation.enabled())
        model.refinement =
          std::make_unique<SolidFollowingRefinement<dim>>(mesh_adaptation,
                                                          fluid.get_dof_handler(),
                                                          model.coupling->get_kernel());

      if (coupling_parameters.points == coupling::CouplingParameters::Points::quadrature)
        {
          // the fluid's node spacing where the solid will be: at each solid cell's centre,
          // or with the mesh adaptation the finest level's (which will be there)
          std::vector<double> h;
          if (model.refinement)
            {
              double finest = std::numeric_limits<double>::max();
              for (unsigned int d = 0; d < dim; ++d)
                finest = std::min(finest,
                                  model.refinement->finest_extent()[d] /
                                    fluid_parameters.velocity_degree);
              h.assign(solid.get_triangulation().n_active_cells(), finest);
            }
          else
            h = fluid_spacing_at_solid_cells<dim>(model.triangulation,
                                                  solid.get_triangulation(),
                                                  fluid_parameters.velocity_degree,
                                                  mpi_communicator);
          TimerOutput::Scope scope(timer, "ifem: set-up");
          model.coupling_points =
            make_quadrature_coupling_points(solid, h, coupling_parameters.point_density);
          model.point_spacing = {*std::min_element(h.begin(), h.end()),
                                 *std::max_element(h.begin(), h.end())};
          model.coupling->set_point_map(model.coupling_points.map);
        }

      model.solver = std::make_unique<IFEMSolver<dim>>(
        fluid, solid, *model.coupling, ifem_parameters, physics, timer);
      model.solver->initialise(model.refinement.get());
      if (model.refinement)
        {
          const auto &r = *model.refinement;
          pcout << "Mesh adaptation: levels " << r.base_level() << " ... " << r.top_level()
                << " (finest cell " << std::setprecision(4) << r.finest_extent()[0];
          for (unsigned int d = 1; d < dim; ++d)
            pcout << " x " << r.finest_extent()[d];
          pcout << "), margin " << mesh_adaptation.margin << " finest cells, ";
          if (mesh_adaptation.level_band > 0)
            pcout << "a band of " << mesh_adaptation.level_band
                  << " finest cells per coarser level, ";
          pcout << "regrid after " << mesh_adaptation.regrid_fraction
                << " of one; at the start " << model.triangulation.n_global_active_cells()
                << " cells, " << fluid.n_dofs() << " fluid DoFs (uniform at the top level: "
                << model.triangulation.n_global_coarse_cells() *
                     (std::size_t(1) << (dim * r.top_level()))
                << " cells)" << std::defaultfloat << "\n";
        }
    }



    template <int dim>
    double
    IFEMScene<dim>::choose_time_step(Model &model, TimerOutput &timer)
    {
      const auto &fluid    = *model.fluid;
      const auto &solid    = *model.solid;
      const auto &coupling = *model.coupling;
      const auto &solver   = *model.solver;
      const auto &physics  = model.physics;

      CouplingReport report;
      report.fluid_degree = fluid_parameters.velocity_degree;
      report.bdf2         = fluid_parameters.time_scheme == fluid::TimeScheme::bdf2;
      report.duration     = scene.end_time - scene.start_time;
      report.fluid_spacing =
        node_spacing_range<dim>(model.triangulation, report.fluid_degree, mpi_communicator);
      report.solid_spacing = node_spacing_range<dim>(solid.get_triangulation(),
                                                     solid_parameters.degree,
                                                     mpi_communicator);
      const bool explicit_coupling =
        ifem_parameters.scheme == IFEMParameters::Scheme::explicit_force;
      const auto             marks = boundary_marks(fluid, coupling);
      ExplicitCouplingBound &bound = report.bound;
      bound                        = estimate_explicit_coupling_bound(fluid,
                                               report.fluid_spacing.first,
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
      report.time_step = dt;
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
                                                report.bdf2,
                                                fluid_parameters.direct_solver_package);
        const double                  rho        = fluid_parameters.density;
        const auto                   &m          = solver.lumped_mass();
        const auto *const             consistent = solver.consistent_inertia_map();
        bound.sign_flip                          = sign_flip.largest(
          solid_mode_operator(solid, m, rho, 1, dt * dt / 4, stiffness, consistent));
        bound.sign_flip_limit = ifem_parameters.sign_flip_limit;
        if (!bound.sign_flip_stable())
          {
            bound.sign_flip_inertia = sign_flip.largest(
              solid_mode_operator(solid, m, rho, 1, 0, stiffness, consistent));
            bound.sign_flip_elastic = sign_flip.largest(
              solid_mode_operator(solid, m, rho, 0, dt * dt / 4, stiffness, consistent));
          }
      }
      report.points_near_boundary = points_reaching_boundary(coupling, marks);
      pcout << describe_coupling<dim>(report, coupling, physics, ifem_parameters);
      if (const auto &points = model.coupling_points; points.map)
        {
          pcout << "  coupling points: " << points.map->n_points()
                << " Gauss points of the solid's " << solid.get_triangulation().n_active_cells()
                << " cells, " << points.min_per_direction << " ... " << points.max_per_direction
                << " per direction (Coupling/Point density "
                << coupling_parameters.point_density
                << " per fluid node spacing at the solid's cells, " << std::setprecision(4)
                << model.point_spacing.first;
          if (model.point_spacing.second > (1 + 1e-9) * model.point_spacing.first)
            pcout << " ... " << model.point_spacing.second;
          pcout
            << std::defaultfloat
            << "); their forces the L2 projection of the nodal force, the nodes' velocity "
               "the L2 projection of theirs; the excess inertia "
            << (solver.consistent_inertia_map() ?
                  "the points' own, (rho_s - rho) w_p a_p (IFEM/Inertia mass = consistent)" :
                  "the nodes' lumped masses' (IFEM/Inertia mass = lumped)")
            << "\n";
        }
      if (explicit_coupling && !ifem_parameters.allow_unstable_time_step)
        check_explicit_time_step(bound, dt);
      return dt;
    }



    template <int dim>
    void
    IFEMScene<dim>::check_explicit_time_step(const ExplicitCouplingBound &bound,
                                             const double                 dt) const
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
        flip << "Its parts: excess inertia " << bound.sign_flip_inertia.ratio << ", elasticity "
             << bound.sign_flip_elastic.ratio
             << ". Use a smaller time step (IFEM/Time step choice = from bound takes "
             << bound.elastic * ifem_parameters.time_step_safety_factor
             << "), or IFEM/Coupling scheme = semi-implicit";
      flip << ", or IFEM/Allow unstable time step = true to run anyway";
      IFEM_CHECK_INPUT(bound.sign_flip_stable(), flip.str());
      step << "Time/Time step: dt = " << std::setprecision(3) << dt
           << " is above the bound of the solid's tethers " << bound.tether
           << " (2 / omega (sqrt(1 + zeta^2) - zeta); IFEM/Tether frequency). Use a smaller "
              "step, IFEM/Coupling scheme = semi-implicit, "
              "or IFEM/Allow unstable time step = true to run anyway";
      IFEM_CHECK_INPUT(dt <= bound.tether, step.str());
    }



    template <int dim>
    void
    IFEMScene<dim>::write_fields(Model &model, SceneOutput<dim> &output) const
    {
      if (!output.writes_records())
        return;
      const auto  &fields = scene.output_fields;
      const double t      = model.solver->time();
      if (fields.count("fluid"))
        {
          DataOut<dim> data_out;
          data_out.attach_dof_handler(model.fluid->get_dof_handler());
          model.fluid->attach_output(data_out);
          output.write(fluid_series,
                       data_out,
                       model.fluid->get_mapping(),
                       fluid_parameters.velocity_degree,
                       t);
        }
      if (fields.count("solid"))
        {
          DataOut<dim> data_out;
          data_out.attach_dof_handler(model.solid->get_dof_handler());
          model.solid->attach_output(data_out);
          const auto mapping = model.solid->deformed_mapping();
          output.write(solid_series, data_out, *mapping, solid_parameters.degree, t);
        }
      if (fields.count("particles"))
        model.coupling->write_particles(output.series(particle_series),
                                        t,
                                        model.solver->point_velocity(),
                                        model.solver->point_force());
    }



    template <int dim>
    void
    IFEMScene<dim>::run_steps(Model       &model,
                              const double dt,
                              Timer       &wall_clock,
                              TimerOutput &timer)
    {
      auto &fluid  = *model.fluid;
      auto &solver = *model.solver;

      const SolidQuantities<dim> quantities(*model.solid,
                                            solver.lumped_mass(),
                                            solid_parameters.tracked_points,
                                            ifem_parameters.check_power_identity);

      // the series in the order of fluid_series, solid_series, particle_series
      SceneOutput<dim> output(scene, mpi_communicator, timer);
      const auto      &fields = scene.output_fields;
      output.add_series(scene.output_name, false, fields.count("fluid") > 0);
      output.add_series("solid", false, fields.count("solid") > 0);
      output.add_series("particles", true, fields.count("particles") > 0);

      // a restart continues from the checkpoint: the solver's state and the output series
      std::vector<double> signature = {double(
                                         Utilities::MPI::n_mpi_processes(mpi_communicator)),
                                       double(fluid.n_dofs()),
                                       double(model.solid->n_dofs()),
                                       dt,
                                       scene.start_time};
      AdaptationRecord    adaptation;
      if (model.refinement)
        adaptation.add(fluid, 0);
      const unsigned int first_step =
        scene.resume ? resume(solver, *model.solid, fluid, output, signature, adaptation) + 1 :
                       1;
      if (!scene.refine_on_resume.empty() || scene.refine_solid_on_resume > 0)
        {
          // this run's checkpoints: those of a scene with the refined grid
          signature[1] = fluid.n_dofs();
          // the start-up report and guard again, for the finer grids and the resumed
          // solid, at the run's time step
          pcout << "On the refined "
                << (scene.refine_on_resume.empty() ?
                      "solid" :
                      (scene.refine_solid_on_resume > 0 ? "fluid and solid grids" :
                                                          "fluid grid"))
                << ", at the resumed state:\n";
          choose_time_step(model, timer);
        }
      // the steps to the end from where the run starts (a resumed run may take another
      // time step than the checkpoint's: Checkpoint/Allow another time step)
      const double       from    = scene.resume ? solver.time() : scene.start_time;
      const double       to_go   = std::max(scene.end_time - from, 0.);
      const unsigned int n_steps = first_step - 1 + TimeSteps::count(to_go, dt);
      // a checkpoint past the end leaves nothing to run (and no steps to time)
      if (from > scene.end_time + 1e-9 * dt)
        {
          std::ostringstream message;
          message << "Time/End time = " << scene.end_time
                  << " is before the time of the checkpoint resumed (Checkpoint/Resume), t = "
                  << solver.time() << " at step " << first_step - 1
                  << ": nothing to run; set a later End time";
          throw InputError(message.str());
        }

      {
        std::string names;
        for (const auto &c : quantities.columns())
          names += (names.empty() ? "" : ", ") + c;
        pcout << "  quantities of interest (solid_quantities.csv): " << names << "\n";
      }
      const auto csv =
        output.make_table("solid_quantities.csv",
                          quantities.columns(),
                          true,
                          scene.resume ? solver.time() :
                                         std::numeric_limits<double>::quiet_NaN());
      // the force on the body of the Force boundary ids and the solid, after every step
      std::unique_ptr<BodyForce<dim>> body_force;
      std::vector<double>             body_row;
      if (flow_functionals.immersed_body_force)
        {
          solver.track_fluid_force_on_solid();
          std::vector<unsigned int> ids(flow_functionals.force_ids.begin(),
                                        flow_functionals.force_ids.end());
          const auto mesh_ids = fluid.get_dof_handler().get_triangulation().get_boundary_ids();
          for (const auto id : ids)
            IFEM_CHECK_INPUT(std::find(mesh_ids.begin(), mesh_ids.end(), id) != mesh_ids.end(),
                             "Flow functionals/Force boundary ids: the fluid mesh has no "
                             "boundary id " +
                               std::to_string(id));
          body_force = std::make_unique<BodyForce<dim>>(ids,
                                                        fluid_parameters.density,
                                                        flow_functionals.reference_velocity,
                                                        flow_functionals.reference_length);
          std::string names;
          for (const auto id : ids)
            names += "boundary " + std::to_string(id) + " + ";
          pcout << "  body force (body_force.csv): " << names
                << "the immersed solid; coefficients 2 F / (rho U^2 L) with U = "
                << flow_functionals.reference_velocity
                << ", L = " << flow_functionals.reference_length << "\n";
        }
      const auto body_csv =
        output.make_table("body_force.csv",
                          body_force ? body_force->columns() : std::vector<std::string>{"time"},
                          body_force != nullptr,
                          scene.resume ? solver.time() :
                                         std::numeric_limits<double>::quiet_NaN());
      auto record_body_force = [&]() {
        if (!body_force)
          return;
        TimerOutput::Scope scope(timer, "ifem: quantities of interest");
        body_row = body_force->evaluate(solver.time(), fluid, solver);
        body_csv->add_row(body_row);
      };

      std::vector<double> qoi;
      auto                compute_qoi = [&]() {
        TimerOutput::Scope scope(timer, "ifem: quantities of interest");
        qoi = quantities.evaluate(solver.time(), solver.power());
      };
      auto record = [&]() {
        compute_qoi();
        csv->add_row(qoi);
      };
      auto write_checkpoint = [&](const unsigned int step) {
        io::CheckpointData data;
        solver.save(data);
        if (model.refinement)
          data.arrays["scene/adaptation"] = adaptation.to_array();
        output.write_checkpoint(data, signature, step);
      };

      if (scene.resume)
        compute_qoi();
      else
        {
          record();
          write_fields(model, output);
        }
      quantities.print(pcout, qoi);
      IdentityMismatch mismatch;
      // a failed step is undone on every rank together (or, if some ranks cannot be reached,
      // the job is ended): StepAgreement
      StepAgreement agreement(mpi_communicator, scene.agreement_timeout, scene.fault_injection);
      unsigned int  last_good_step = first_step - 1;
      try
        {
          for (unsigned int step = first_step; step <= n_steps; ++step)
            {
              const double remaining = scene.end_time - solver.time();
              const double used_dt   = step == n_steps ? TimeSteps::last(remaining, dt) : dt;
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
              record_body_force();
              if (ifem_parameters.check_power_identity)
                mismatch.add(solver);
              if (model.refinement && step < n_steps)
                if (const unsigned int passes = solver.follow_solid())
                  adaptation.add(fluid, passes);
              if (output.progress_due(step, n_steps))
                print_progress(
                  step, used_dt, fluid, adaptation, quantities, qoi, body_row, wall_clock);
              if (output.output_due(step, n_steps))
                write_fields(model, output);
              if (output.checkpoint_due(step, n_steps))
                write_checkpoint(step);
            }
        }
      catch (const RunAborted &)
        {
          // the solver went back to the state of the failed step's start
          record();
          write_fields(model, output);
          if (scene.checkpoint_interval)
            write_checkpoint(last_good_step);
          print_stop(solver.time(), output);
          throw;
        }

      quantities.print(pcout, qoi);
      if (body_force && !body_row.empty())
        body_force->print(pcout, body_row);
      if (scene.output_interval)
        {
          pcout << "  output in " << output.directory() << ":" << output.series_files("")
                << " (" << output.max_records() << " records each), solid_quantities.csv\n";
        }
      print_summary(fluid,
                    solver,
                    mismatch,
                    adaptation,
                    wall_clock,
                    timer,
                    n_steps,
                    n_steps + 1 - first_step);
    }



    template <int dim>
    void
    IFEMScene<dim>::print_stop(const double time, const SceneOutput<dim> &output)
    {
      const bool fields = scene.output_interval && !scene.output_fields.empty();
      pcout << "  run stopped after t = " << std::setprecision(6) << time;
      if (fields)
        {
          pcout << "; the last good state is the last record of"
                << output.series_files(output.directory() + "/");
        }
      if (scene.checkpoint_interval)
        pcout << (fields ? " and of " : "; it is in ") << output.checkpoint_file();
      pcout << std::endl;
    }



    template <int dim>
    unsigned int
    IFEMScene<dim>::resume(IFEMSolver<dim>                   &solver,
                           const solid::LagrangianSolid<dim> &solid,
                           const fluid::NavierStokes<dim>    &fluid,
                           SceneOutput<dim>                  &output,
                           const std::vector<double>         &signature,
                           AdaptationRecord                  &adaptation)
    {
      unsigned int              step = 0;
      std::vector<unsigned int> free_entries;
      if (scene.another_time_step)
        free_entries.push_back(3);
      if (scene.refine_solid_on_resume > 0)
        free_entries.push_back(2); // checked against the coarser solid below
      io::CheckpointData resumed = output.read_checkpoint(
        signature,
        [](const std::vector<double> &v) {
          std::ostringstream d;
          d << int(v[0]) << " MPI ranks, " << int(v[1]) << " fluid and " << int(v[2])
            << " solid DoFs, dt = " << v[3] << ", start time " << v[4];
          return d.str();
        },
        step,
        free_entries);
      std::unique_ptr<solid::LagrangianSolid<dim>> coarse_solid;
      if (scene.refine_solid_on_resume > 0)
        {
          // the checkpoint's solid: this scene's with fewer global refinements
          GridDescription coarse_grid = solid_grid;
          coarse_grid.initial_refinements -= scene.refine_solid_on_resume;
          coarse_solid = std::make_unique<solid::LagrangianSolid<dim>>(coarse_grid,
                                                                       material_parameters,
                                                                       solid_parameters.degree,
                                                                       mpi_communicator);
          coarse_solid->displacement = io::from_std(resumed.array("ifem/displacement"));
          coarse_solid->velocity     = io::from_std(resumed.array("ifem/velocity"));
          const std::string before =
            describe_solid_state(*coarse_solid, io::from_std(resumed.array("ifem/force")));
          solver.refine_checkpoint_solid(resumed, *coarse_solid);
          pcout << "  solid refined on resume (Checkpoint/Refine solid on resume = "
                << scene.refine_solid_on_resume
                << "): " << coarse_solid->get_triangulation().n_active_cells() << " -> "
                << solid.get_triangulation().n_active_cells() << " cells, "
                << coarse_solid->n_nodes() << " -> " << solid.n_nodes() << " nodes\n"
                << "    checkpoint's solid: " << before << "\n";
        }
      solver.load(resumed);
      if (coarse_solid)
        pcout << "    refined solid:      "
              << describe_solid_state(solid, io::from_std(resumed.array("ifem/force"))) << "\n";
      if (const auto counts = resumed.arrays.find("scene/adaptation");
          counts != resumed.arrays.end())
        adaptation.from_array(counts->second);
      pcout << "  resumed from " << output.checkpoint_file() << " at step " << step
            << ", t = " << std::setprecision(6) << solver.time() << "\n";
      if (const double then = resumed.array("scene/signature")[3]; then != signature[3])
        pcout << "  time step changed on resume (Checkpoint/Allow another time step): dt = "
              << then << " -> " << signature[3] << "\n";
      if (!scene.refine_on_resume.empty())
        {
          std::vector<std::shared_ptr<const Function<dim>>> indicators;
          for (const auto &expression :
               Utilities::split_string_list(scene.refine_on_resume, '|'))
            indicators.push_back(make_parsed_function<dim>(
              expression, 1, {}, "Checkpoint/Refine fluid on resume"));
          const auto cells =
            fluid.get_dof_handler().get_triangulation().n_global_active_cells();
          const auto         dofs   = fluid.n_dofs();
          const auto         before = fluid.energy_and_divergence();
          const unsigned int passes = solver.refine_fluid_where(indicators);
          IFEM_CHECK_INPUT(passes > 0,
                           "Checkpoint/Refine fluid on resume: no expression is positive at "
                           "a cell centre of the fluid grid; nothing refined");
          const auto after = fluid.energy_and_divergence();
          pcout << "  fluid refined on resume (Checkpoint/Refine fluid on resume, " << passes
                << " pass" << (passes > 1 ? "es" : "") << "): " << cells << " -> "
                << fluid.get_dof_handler().get_triangulation().n_global_active_cells()
                << " cells, " << dofs << " -> " << fluid.n_dofs() << " DoFs; (1/2) int |v|^2 "
                << std::setprecision(10) << before.first << " -> " << after.first
                << ", ||div v|| " << std::setprecision(4) << before.second << " -> "
                << after.second << "\n";
        }
      return step;
    }



    template <int dim>
    void
    IFEMScene<dim>::print_progress(const unsigned int              step,
                                   const double                    dt,
                                   const fluid::NavierStokes<dim> &fluid,
                                   const AdaptationRecord         &adaptation,
                                   const SolidQuantities<dim>     &quantities,
                                   const std::vector<double>      &qoi,
                                   const std::vector<double>      &body_row,
                                   const Timer                    &wall_clock)
    {
      pcout << "  step " << std::setw(6) << step << "  t = " << std::scientific
            << std::setprecision(4) << fluid.time() << "  CFL = " << std::fixed
            << std::setprecision(3) << fluid.cfl_number(dt) << std::scientific
            << "  centroid v = (";
      for (unsigned int c = 0; c < dim; ++c)
        pcout << (c ? ", " : "") << std::setprecision(4) << qoi[1 + dim + c];
      pcout << ")  " << (dim == 2 ? "area" : "volume") << " change = " << std::setprecision(2)
            << quantities.volume_change(qoi) << std::defaultfloat;
      if (!body_row.empty())
        {
          const unsigned int first = 1 + dim * (flow_functionals.force_ids.size() + 1);
          pcout << "  body F = (";
          for (unsigned int c = 0; c < dim; ++c)
            pcout << (c ? ", " : "") << std::setprecision(5) << body_row[first + c];
          pcout << ")";
        }
      if (mesh_adaptation.enabled())
        pcout << "  cells "
              << fluid.get_dof_handler().get_triangulation().n_global_active_cells()
              << ", regrids " << adaptation.regrids;
      if (options.print_timing)
        pcout << "  wall = " << std::fixed << std::setprecision(1) << wall_clock.wall_time()
              << " s" << std::defaultfloat;
      pcout << std::endl;
    }



    template <int dim>
    void
    IFEMScene<dim>::IdentityMismatch::add(const IFEMSolver<dim> &solver)
    {
      const auto [p_s, p_f] = solver.power();
      power = std::max(power, std::abs(p_s - p_f) / std::max(std::abs(p_s), 1e-300));
      const auto [m_s, m_f] = solver.momentum();
      momentum = std::max(momentum, (m_s - m_f).norm() / std::max(m_s.norm(), 1e-300));
    }



    template <int dim>
    void
    IFEMScene<dim>::AdaptationRecord::add(const fluid::NavierStokes<dim> &fluid,
                                          const unsigned int              n_passes)
    {
      const unsigned int cells =
        fluid.get_dof_handler().get_triangulation().n_global_active_cells();
      min_cells = std::min(min_cells, cells);
      max_cells = std::max(max_cells, cells);
      if (n_passes > 0)
        {
          ++regrids;
          passes += n_passes;
        }
    }



    template <int dim>
    std::vector<double>
    IFEMScene<dim>::AdaptationRecord::to_array() const
    {
      return {double(regrids), double(passes), double(min_cells), double(max_cells)};
    }



    template <int dim>
    void
    IFEMScene<dim>::AdaptationRecord::from_array(const std::vector<double> &counts)
    {
      IFEM_CHECK_INPUT(counts.size() == 4,
                       "Checkpoint/Resume: the checkpoint's adaptation record is damaged");
      regrids   = static_cast<unsigned int>(counts[0]);
      passes    = static_cast<unsigned int>(counts[1]);
      min_cells = static_cast<unsigned int>(counts[2]);
      max_cells = static_cast<unsigned int>(counts[3]);
    }



    template <int dim>
    void
    IFEMScene<dim>::print_summary(const fluid::NavierStokes<dim> &fluid,
                                  const IFEMSolver<dim>          &solver,
                                  const IdentityMismatch         &mismatch,
                                  const AdaptationRecord         &adaptation,
                                  const Timer                    &wall_clock,
                                  TimerOutput                    &timer,
                                  const unsigned int              n_steps,
                                  const unsigned int              steps_run)
    {
      if (mesh_adaptation.enabled())
        {
          pcout << "  mesh adaptation: " << adaptation.regrids << " regrids in " << n_steps
                << " steps (" << adaptation.passes << " refine/coarsen passes), "
                << adaptation.min_cells << " ... " << adaptation.max_cells << " cells";
          if (options.print_timing)
            {
              // the regrids' share: the fluid's transfer and set-up, the criterion and the
              // coupling's rebuild (the start's adaptation included)
              const auto times  = timer.get_summary_data(TimerOutput::total_wall_time);
              double     regrid = 0;
              for (const auto &name : {"fluid: regrid", "ifem: regrid (criterion, coupling)"})
                if (const auto t = times.find(name); t != times.end())
                  regrid += t->second;
              pcout << ", " << std::fixed << std::setprecision(2) << regrid << " s ("
                    << std::setprecision(1) << 100 * regrid / wall_clock.wall_time()
                    << " % of the run, " << std::setprecision(1)
                    << 1e3 * regrid / std::max(adaptation.regrids, 1u) << " ms per regrid)"
                    << std::defaultfloat;
            }
          pcout << "\n";
        }
      if (ifem_parameters.check_power_identity)
        pcout
          << "  power identity: max |F.v_s - b.v| / |F.v_s| over the steps = "
          << std::scientific << std::setprecision(1) << mismatch.power
          << " (b as the fluid receives it)\n"
          << "  momentum identity: max |sum_J b_J - sum_I F_I| / |sum_I F_I| over the steps = "
          << mismatch.momentum << std::defaultfloat << "\n";
      if (ifem_parameters.scheme == IFEMParameters::Scheme::semi_implicit &&
          options.print_timing) // the counts depend on the machine's timing
        {
          const auto &stats = fluid.added_operator_statistics();
          pcout << "  semi-implicit solves: " << stats.solves << ", GMRES iterations "
                << std::fixed << std::setprecision(2)
                << double(stats.iterations) / std::max(stats.solves, 1u) << " per solve (max "
                << stats.max_iterations << "), " << stats.factorisations
                << " factorisations of J + L (" << stats.nonzeros << " non-zeros"
                << (stats.added_entries > 0 ?
                      " of J and " + std::to_string(stats.added_entries) + " entries of L" :
                      std::string())
                << (stats.symmetrised > 0 ? "; " + std::to_string(stats.symmetrised) +
                                              " of them with C's symmetric part" :
                                            std::string())
                << (stats.unsymmetric_retries > 0 ?
                      "; " + std::to_string(stats.unsymmetric_retries) +
                        " solve(s) repeated with the true J + L factorised, which every "
                        "later factorisation is" :
                      std::string())
                << "); " << stats.capacitance_solves << " capacitance solves ("
                << stats.capacitance_band_solves
                << " in the fluid band's space; the last of size " << stats.capacitance_size
                << "; their dense systems: " << stats.capacitance_lu << " LU factorisations, "
                << stats.capacitance_reference_solves
                << " solves preconditioned by an earlier one, "
                << double(stats.capacitance_reference_iterations) /
                     std::max<std::size_t>(stats.capacitance_reference_solves, 1)
                << " GMRES iterations each), " << stats.capacitance_columns
                << " band DoFs with J^-1 computed on them (held now " << stats.capacitance_band
                << ", the band cut down " << stats.capacitance_compactions
                << " times); capacitance solver memory " << std::setprecision(1)
                << stats.capacitance_memory << " MB (peak " << stats.capacitance_peak_memory
                << " MB)" << std::defaultfloat << "\n";
          if (stats.by_cost_steps[0] + stats.by_cost_steps[1] > 0)
            pcout << "  semi-implicit solver by cost: capacitance " << stats.by_cost_steps[0]
                  << " steps (last measured " << std::fixed << std::setprecision(1)
                  << 1e3 * stats.by_cost_costs[0] << " ms per step), gmres "
                  << stats.by_cost_steps[1] << " steps (" << 1e3 * stats.by_cost_costs[1]
                  << " ms), " << stats.by_cost_switches << " changes of path"
                  << std::defaultfloat << "\n";
        }
      // (deterministic: printed also without timing when the tangent may be kept)
      if (ifem_parameters.scheme == IFEMParameters::Scheme::semi_implicit &&
          (options.print_timing || ifem_parameters.tangent_update_tolerance > 0))
        {
          const auto [computed, kept] = solver.tangent_counts();
          pcout << "  tangent stiffness: computed " << computed << " times, kept for " << kept
                << " steps (IFEM/Tangent update tolerance = "
                << ifem_parameters.tangent_update_tolerance << ")\n";
        }
      // iteration counts differ between library versions: with the timing only
      if (options.print_timing && fluid.fgmres_statistics().solves > 0)
        pcout << fluid::describe(fluid.fgmres_statistics()) << "\n";
      if (options.print_timing)
        pcout << "  wall time " << std::fixed << std::setprecision(2) << wall_clock.wall_time()
              << " s, " << std::setprecision(2)
              << 1e3 * wall_clock.wall_time() / std::max(steps_run, 1u) << " ms per step"
              << std::defaultfloat << "\n";
    }



    template class IFEMScene<2>;
    template class IFEMScene<3>;
  } // namespace app
} // namespace ifem
