// NavierStokes: set-up (DoFs, constraints, sparsity), the state and its history, and the
// checks on a solution. The cell terms are in navier_stokes_assembly.cc (and
// cell_assembler.cc), the time step and Newton's method in navier_stokes_time_step.cc,
// what is computed from a solution in navier_stokes_postprocessing.cc.

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/solution_transfer.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/base/parsed_function.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/lac/condensation.h>

#include <cmath>
#include <set>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      using VectorType = TrilinosWrappers::MPI::Vector;
    } // namespace



    template <int dim>
    NavierStokes<dim>::NavierStokes(parallel::distributed::Triangulation<dim> &triangulation,
                                    const FluidParameters                     &parameters,
                                    BoundaryConditions<dim> &boundary_conditions,
                                    TimerOutput             &timer)
      : triangulation(triangulation)
      , parameters(parameters)
      , boundary_conditions(boundary_conditions)
      , timer(timer)
      , mpi_communicator(triangulation.get_communicator())
      , fe(FE_Q<dim>(parameters.velocity_degree),
           dim,
           FE_Q<dim>(parameters.velocity_degree - 1),
           1)
      , mapping(parameters.mapping_degree)
      , dof_handler(triangulation)
      , direct_solver(parameters.direct_solver_package,
                      lac::MumpsFactorisation::ordering_for(dim))
    {
      if (!parameters.body_force.empty())
        body_force = make_parsed_function<dim>(parameters.body_force,
                                               dim,
                                               boundary_conditions.constants(),
                                               "Fluid/Body force");
    }



    template <int dim>
    NavierStokes<dim>::~NavierStokes()
    {
      dof_handler.clear();
    }



    template <int dim>
    void
    NavierStokes<dim>::setup(const double start_time)
    {
      TimerOutput::Scope scope(timer, "fluid: setup");
      current_time = start_time;
      boundary_conditions.set_time(start_time);
      if (body_force)
        body_force->set_time(start_time);
      setup_mesh_dependent();

      VectorType owned(locally_owned_dofs, mpi_communicator);
      start_mismatch = mismatch_with_dirichlet_data(owned);
      current_constraints.distribute(owned);
      present_solution = owned;
      old_solution     = owned;
      accept_solution();
      matrix_is_factorised = false;
      n_steps_taken        = 0;
    }



    template <int dim>
    void
    NavierStokes<dim>::execute_refinement()
    {
      TimerOutput::Scope scope(timer, "fluid: regrid");
      AssertThrow(!added_operator,
                  ExcMessage("the fluid mesh cannot be refined while an added operator is "
                             "set (its matrix lives on the old mesh)"));
      // the solution and its BDF2 history level, carried to the new mesh
      parallel::distributed::SolutionTransfer<dim, VectorType> transfer(dof_handler);
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(
        std::vector<const VectorType *>{&present_solution, &old_solution});
      triangulation.execute_coarsening_and_refinement();
      setup_mesh_dependent();

      VectorType                present(locally_owned_dofs, mpi_communicator);
      VectorType                old(locally_owned_dofs, mpi_communicator);
      std::vector<VectorType *> transferred{&present, &old};
      transfer.interpolate(transferred);
      // hanging nodes conforming; the present state takes the Dirichlet data of its time,
      // the older one keeps its (transferred) boundary values
      current_constraints.distribute(present);
      AffineConstraints<double> hanging(locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, hanging);
      hanging.close();
      hanging.distribute(old);
      present_solution = present;
      old_solution     = old;
      accept_solution();
      matrix_is_factorised = false;
    }



    template <int dim>
    void
    NavierStokes<dim>::setup_mesh_dependent()
    {
      std::set<types::boundary_id> mesh_ids;
      for (const auto id : triangulation.get_boundary_ids())
        mesh_ids.insert(id);
      mesh_ids = Utilities::MPI::compute_set_union(mesh_ids, mpi_communicator);
      boundary_conditions.check_boundary_ids(mesh_ids);
      pin_pressure = boundary_conditions.velocity_prescribed_everywhere(mesh_ids);

      point_cache.clear(); // (re)built for this mesh on first use
      boundary_force_data.clear();
      // the solvers refer to the matrices rebuilt below until they are destroyed (MUMPS reads
      // its matrix in Amesos_Mumps::Destroy), and the Laplace AMG is that of the old mesh
      direct_solver.clear();
      saddle_point_solver.clear();
      matrix_is_factorised = false;
      // the mapping's support points (manifold queries), once per mesh
      mapping.initialize(MappingQ<dim>(parameters.mapping_degree), triangulation);
      dof_handler.distribute_dofs(fe);
      std::vector<unsigned int> block_component(dim + 1, 0);
      block_component[dim] = 1;
      // No component-wise renumbering: on a distributed mesh it makes the locally owned
      // index sets non-contiguous, which deal.II 9.4's consensus algorithms (DataOut's
      // ghost import) deadlock on. The pressure DoFs are kept as an IndexSet instead.

      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
      const FEValuesExtractors::Scalar pressure(dim);
      owned_pressure_dofs = DoFTools::extract_dofs(dof_handler, fe.component_mask(pressure));
      n_velocity_dofs     = DoFTools::count_dofs_per_fe_block(dof_handler, block_component)[0];

      make_constraints();

      {
        TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs,
                                                   locally_owned_dofs,
                                                   locally_relevant_dofs,
                                                   mpi_communicator);
        make_system_sparsity(sparsity);
        sparsity.compress();
        system_matrix.reinit(sparsity);
      }
      if (parameters.linear_solver == LinearSolver::fgmres)
        {
          // the velocity and pressure blocks, no coupling between them
          TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs,
                                                     locally_owned_dofs,
                                                     locally_relevant_dofs,
                                                     mpi_communicator);
          make_system_sparsity(sparsity, [](const unsigned int c, const unsigned int d) {
            return (c < dim) == (d < dim);
          });
          sparsity.compress();
          preconditioner_matrix.reinit(sparsity);
          pressure_laplace_matrix.reinit(sparsity);
          saddle_point_solver.reinit(locally_owned_dofs, owned_pressure_dofs, mpi_communicator);
        }

      system_rhs.reinit(locally_owned_dofs, mpi_communicator);
      for (auto &w : work)
        w.reinit(locally_owned_dofs, mpi_communicator);
      if (added_solver)
        added_solver->reinit();
      for (auto *v : {&present_solution,
                      &old_solution,
                      &history,
                      &extrapolated,
                      &evaluation_point,
                      &normalised_solution})
        v->reinit(locally_owned_dofs, locally_relevant_dofs, mpi_communicator);
    }



    template <int dim>
    double
    NavierStokes<dim>::mismatch_with_dirichlet_data(const VectorType &initial) const
    {
      // the Dirichlet data are the inhomogeneities of the constraints without hanging-node
      // entries (a hanging node's line has entries; the pinned pressure is homogeneous)
      double difference = 0, scale = 0;
      for (const auto i : locally_owned_dofs)
        {
          scale = std::max(scale, std::abs(initial[i]));
          if (current_constraints.is_constrained(i) &&
              current_constraints.get_constraint_entries(i)->empty())
            {
              const double g = current_constraints.get_inhomogeneity(i);
              scale          = std::max(scale, std::abs(g));
              difference     = std::max(difference, std::abs(initial[i] - g));
            }
        }
      difference = Utilities::MPI::max(difference, mpi_communicator);
      scale      = Utilities::MPI::max(scale, mpi_communicator);
      // the same function interpolated twice agrees to round-off
      return difference > 1e-12 * scale ? difference / scale : 0.;
    }



    template <int dim>
    void
    NavierStokes<dim>::make_constraints()
    {
      types::global_dof_index pinned = numbers::invalid_dof_index;
      if (pin_pressure)
        {
          const types::global_dof_index first = owned_pressure_dofs.n_elements() > 0 ?
                                                  *owned_pressure_dofs.begin() :
                                                  dof_handler.n_dofs();
          pinned                              = Utilities::MPI::min(first, mpi_communicator);
        }

      for (const bool homogeneous : {true, false})
        {
          AffineConstraints<double> &c = homogeneous ? zero_constraints : current_constraints;
          c.clear();
          c.reinit(locally_relevant_dofs);
          DoFTools::make_hanging_node_constraints(dof_handler, c);
          for (const auto &d : boundary_conditions.dirichlet())
            for (const auto id : d.ids)
              {
                if (homogeneous)
                  VectorTools::interpolate_boundary_values(
                    mapping, dof_handler, id, Functions::ZeroFunction<dim>(dim + 1), c, d.mask);
                else
                  VectorTools::interpolate_boundary_values(
                    mapping, dof_handler, id, *d.function, c, d.mask);
              }
          if (pinned != numbers::invalid_dof_index &&
              locally_relevant_dofs.is_element(pinned) && !c.is_constrained(pinned))
            c.add_line(pinned);
          c.close();
        }

      // The pressure Laplacian of the Cahouet-Chabard preconditioner: p = 0 on the
      // boundaries where the velocity is not prescribed (do-nothing, traction).
      pressure_laplace_constraints.clear();
      pressure_laplace_constraints.reinit(locally_relevant_dofs);
      pressure_laplace_constraints.merge(zero_constraints);
      {
        std::set<types::boundary_id> natural;
        for (const auto id : triangulation.get_boundary_ids())
          natural.insert(id);
        for (const auto &d : boundary_conditions.dirichlet())
          if (d.mask.n_selected_components() == dim)
            for (const auto id : d.ids)
              natural.erase(id);
        const FEValuesExtractors::Scalar pressure(dim);
        for (const auto id : natural)
          VectorTools::interpolate_boundary_values(mapping,
                                                   dof_handler,
                                                   id,
                                                   Functions::ZeroFunction<dim>(dim + 1),
                                                   pressure_laplace_constraints,
                                                   fe.component_mask(pressure));
      }
      pressure_laplace_constraints.close();
    }



    template <int dim>
    void
    NavierStokes<dim>::set_initial_velocity(const Function<dim> &velocity)
    {
      AssertThrow(velocity.n_components == dim + 1,
                  ExcDimensionMismatch(velocity.n_components, dim + 1));
      VectorType owned(locally_owned_dofs, mpi_communicator);
      VectorTools::interpolate(mapping, dof_handler, velocity, owned);
      start_mismatch = mismatch_with_dirichlet_data(owned);
      current_constraints.distribute(owned);
      present_solution = owned;
      old_solution     = owned;
      accept_solution();
    }



    template <int dim>
    void
    NavierStokes<dim>::add_condensed(const VectorType &b,
                                     const double      factor,
                                     VectorType       &dst) const
    {
      lac::add_condensed(zero_constraints, locally_owned_dofs, b, factor, dst);
    }



    template <int dim>
    void
    NavierStokes<dim>::set_added_operator(const lac::AddedOperator      *op,
                                          const lac::AddedOperatorSolve &settings)
    {
      IFEM_CHECK_INPUT(op == nullptr || parameters.linear_solver == LinearSolver::direct,
                       "Fluid/Linear solver: an operator added to the fluid's equations "
                       "(the semi-implicit IFEM coupling) needs the direct solver");
      // The solver outlives an operator taken away (as for a regrid, which sets it again on
      // the new mesh): what its solves have cost, and the measured choice of path, go on
      // over the whole run; its factorisations are renewed (reinit() on new DoFs)
      if ((op == nullptr) != (added_operator == nullptr))
        {
          matrix_is_factorised = false; // the next step factorises what it needs
          if (op != nullptr && !added_solver)
            added_solver = std::make_unique<lac::AddedOperatorSolver>(
              zero_constraints,
              locally_owned_dofs,
              locally_relevant_dofs,
              mpi_communicator,
              parameters.direct_solver_package,
              [this](TrilinosWrappers::SparsityPattern &sparsity) {
                make_system_sparsity(sparsity);
              },
              timer);
        }
      added_operator = op;
      if (op != nullptr)
        added_solver->set_operator(*op, settings);
    }



    template <int dim>
    void
    NavierStokes<dim>::make_system_sparsity(
      TrilinosWrappers::SparsityPattern                                 &sparsity,
      const std::function<bool(const unsigned int, const unsigned int)> &couples) const
    {
      Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1);
      for (unsigned int c = 0; c < dim + 1; ++c)
        for (unsigned int d = 0; d < dim + 1; ++d)
          coupling[c][d] = couples(c, d) ? DoFTools::always : DoFTools::none;
      DoFTools::make_sparsity_pattern(dof_handler,
                                      coupling,
                                      sparsity,
                                      zero_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(mpi_communicator));
    }



    template <int dim>
    typename NavierStokes<dim>::State
    NavierStokes<dim>::get_state() const
    {
      State state;
      state.present = present_solution;
      state.old     = old_solution;
      state.time    = current_time;
      state.last_dt = last_dt;
      state.n_steps = n_steps_taken;
      return state;
    }



    template <int dim>
    void
    NavierStokes<dim>::set_state(const State &state)
    {
      present_solution = state.present;
      old_solution     = state.old;
      current_time     = state.time;
      last_dt          = state.last_dt;
      n_steps_taken    = state.n_steps;
      // the CFL number of the state's last step (the growth check of advance())
      last_cfl = last_dt > 0 ? cfl_of(present_solution, last_dt) : 0;
      boundary_conditions.set_time(current_time);
      make_constraints();
      accept_solution();
    }



    template <int dim>
    void
    NavierStokes<dim>::copy_solution(TrilinosWrappers::MPI::Vector &owned) const
    {
      if (owned.size() != dof_handler.n_dofs())
        owned.reinit(locally_owned_dofs, mpi_communicator);
      owned = solution();
    }



    template <int dim>
    void
    NavierStokes<dim>::check_finite(const VectorType &ghosted, const double time) const
    {
      VectorType &owned = work[0];
      owned             = ghosted;
      if (!std::isfinite(owned.l2_norm()))
        throw RunAborted("fluid: the solution is not finite at t = " + std::to_string(time) +
                         " (too large a time step for the convection scheme? see the CFL "
                         "number in the progress lines)");
    }



    template <int dim>
    void
    NavierStokes<dim>::accept_solution()
    {
      if (pin_pressure)
        {
          VectorType &owned = work[0];
          owned             = present_solution;
          const double mean = mean_pressure(present_solution);
          for (const auto i : owned_pressure_dofs)
            owned(i) -= mean;
          owned.compress(VectorOperation::add);
          normalised_solution = owned;
        }
    }



    template <int dim>
    double
    NavierStokes<dim>::mean_pressure(const VectorType &ghosted) const
    {
      const QGauss<dim>   quadrature(parameters.velocity_degree + 1);
      FEValues<dim>       fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
      std::vector<double> p(quadrature.size());
      double              integral = 0, volume = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[FEValuesExtractors::Scalar(dim)].get_function_values(ghosted, p);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                integral += p[q] * fe_values.JxW(q);
                volume += fe_values.JxW(q);
              }
          }
      return Utilities::MPI::sum(integral, mpi_communicator) /
             Utilities::MPI::sum(volume, mpi_communicator);
    }



    template <int dim>
    double
    NavierStokes<dim>::cfl_number(const double dt) const
    {
      return cfl_of(present_solution, dt);
    }



    template <int dim>
    double
    NavierStokes<dim>::cfl_of(const TrilinosWrappers::MPI::Vector &ghosted,
                              const double                         dt) const
    {
      const QGauss<dim>           quadrature(2);
      FEValues<dim>               fe_values(mapping, fe, quadrature, update_values);
      std::vector<Tensor<1, dim>> v(quadrature.size());
      double                      cfl = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[FEValuesExtractors::Vector(0)].get_function_values(ghosted, v);
            double vmax = 0;
            for (const auto &vq : v)
              vmax = std::max(vmax, vq.norm());
            cfl = std::max(cfl,
                           vmax * dt * parameters.velocity_degree /
                             cell->minimum_vertex_distance());
          }
      return Utilities::MPI::max(cfl, mpi_communicator);
    }



    template class NavierStokes<2>;
    template class NavierStokes<3>;
  } // namespace fluid
} // namespace ifem
