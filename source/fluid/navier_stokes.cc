#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/fluid/navier_stokes.h>

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <unordered_set>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * Block upper-triangular preconditioner for the saddle-point matrix K = [A B^T; B 0]:
       * z_p = S~^{-1} r_p, then z_u = A^{-1} (r_u - B^T z_p), with the Cahouet-Chabard
       * approximation of the Schur complement S = B A^{-1} B^T for A = rho a0/dt M + mu L:
       *
       *   -S~^{-1} = (mu + gamma) M_p^{-1} + (rho a0 / dt) L_p^{-1}
       *
       * (the second term only for transient steps; for the steady equations it is the
       * pressure mass matrix alone). A^{-1} and M_p^{-1} are one AMG cycle on the
       * block-diagonal diag(A, M_p / (mu + gamma)), whose blocks do not couple; L_p^{-1} is one
       * AMG cycle on diag(M_u, L_p), L_p the pressure Laplacian with p = 0 where the velocity
       * is not prescribed.
       */
      class BlockTriangularPreconditioner
      {
      public:
        BlockTriangularPreconditioner(const TrilinosWrappers::SparseMatrix    &system_matrix,
                                      const TrilinosWrappers::PreconditionAMG &amg,
                                      const TrilinosWrappers::PreconditionAMG *laplace_amg,
                                      const AffineConstraints<double> &laplace_constraints,
                                      const double                     laplace_coefficient,
                                      const IndexSet                  &owned_pressure_dofs,
                                      const IndexSet                  &owned_dofs,
                                      const MPI_Comm                   comm)
          : system_matrix(system_matrix)
          , amg(amg)
          , laplace_amg(laplace_amg)
          , laplace_constraints(laplace_constraints)
          , laplace_coefficient(laplace_coefficient)
          , owned_pressure_dofs(owned_pressure_dofs)
          , tmp(owned_dofs, comm)
          , tmp2(owned_dofs, comm)
          , tmp3(owned_dofs, comm)
        {
        }

        void
        vmult(VectorType &dst, const VectorType &src) const
        {
          // pressure part: z_p = -(mu + gamma) M_p^{-1} r_p - (rho a0/dt) L_p^{-1} r_p
          tmp = 0;
          for (const auto i : owned_pressure_dofs)
            tmp(i) = src(i);
          tmp.compress(VectorOperation::insert);
          amg.vmult(dst, tmp);
          if (laplace_amg)
            {
              laplace_amg->vmult(tmp3, tmp);
              laplace_constraints.set_zero(tmp3);
            }
          tmp = 0;
          for (const auto i : owned_pressure_dofs)
            tmp(i) = -dst(i) - (laplace_amg ? laplace_coefficient * tmp3(i) : 0.0);
          tmp.compress(VectorOperation::insert);
          // velocity part: r_u - B^T z_p
          system_matrix.vmult(tmp2, tmp);
          tmp2.sadd(-1.0, 1.0, src);
          for (const auto i : owned_pressure_dofs)
            tmp2(i) = 0;
          tmp2.compress(VectorOperation::insert);
          amg.vmult(dst, tmp2);
          for (const auto i : owned_pressure_dofs)
            dst(i) = tmp(i);
          dst.compress(VectorOperation::insert);
        }

      private:
        const TrilinosWrappers::SparseMatrix    &system_matrix;
        const TrilinosWrappers::PreconditionAMG &amg;
        const TrilinosWrappers::PreconditionAMG *laplace_amg;
        const AffineConstraints<double>         &laplace_constraints;
        const double                             laplace_coefficient;
        const IndexSet                          &owned_pressure_dofs;
        mutable VectorType                       tmp, tmp2, tmp3;
      };

      /** A matrix (or preconditioner) whose vmult is the function @p F (dst, src). */
      template <typename F>
      class FunctionOperator
      {
      public:
        explicit FunctionOperator(const F &function)
          : function(function)
        {
        }
        void
        vmult(VectorType &dst, const VectorType &src) const
        {
          function(dst, src);
        }

      private:
        const F &function;
      };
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

      std::set<types::boundary_id> mesh_ids;
      for (const auto id : triangulation.get_boundary_ids())
        mesh_ids.insert(id);
      mesh_ids = Utilities::MPI::compute_set_union(mesh_ids, mpi_communicator);
      boundary_conditions.check_boundary_ids(mesh_ids);
      pin_pressure = boundary_conditions.velocity_prescribed_everywhere(mesh_ids);

      point_cache.clear(); // (re)built for this mesh on first use
      boundary_force_data.clear();
      // the mesh is fixed: compute the mapping's support points (manifold queries) once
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
        }

      system_rhs.reinit(locally_owned_dofs, mpi_communicator);
      for (auto &w : work)
        w.reinit(locally_owned_dofs, mpi_communicator);
      for (auto &w : added_work)
        w.reinit(locally_owned_dofs, mpi_communicator);
      coupled_factorisation_stale = true;
      for (auto *v : {&present_solution,
                      &old_solution,
                      &history,
                      &extrapolated,
                      &evaluation_point,
                      &normalised_solution})
        v->reinit(locally_owned_dofs, locally_relevant_dofs, mpi_communicator);

      VectorType owned(locally_owned_dofs, mpi_communicator);
      start_mismatch = mismatch_with_dirichlet_data(owned);
      current_constraints.distribute(owned);
      present_solution = owned;
      old_solution     = owned;
      accept_solution();
      matrix_is_factorised = false;
      if (capacitance)
        capacitance->clear();
      n_steps_taken = 0;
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
    template <typename CellFilter, typename CellAction>
    void
    NavierStokes<dim>::cell_loop(const StepForm   &form,
                                 const bool        assemble_matrix,
                                 const CellFilter &filter,
                                 const CellAction &action) const
    {
      const bool assemble_preconditioner =
        assemble_matrix && parameters.linear_solver == LinearSolver::fgmres;
      const bool assemble_pressure_laplace =
        assemble_preconditioner && form.mass_coefficient != 0;

      const QGauss<dim>     quadrature(parameters.velocity_degree + 1);
      const QGauss<dim - 1> face_quadrature(parameters.velocity_degree + 1);
      UpdateFlags           flags = update_values | update_gradients | update_JxW_values;
      if (body_force)
        flags |= update_quadrature_points;
      FEValues<dim>     fe_values(mapping, fe, quadrature, flags);
      FEFaceValues<dim> fe_face_values(mapping,
                                       fe,
                                       face_quadrature,
                                       update_values | update_quadrature_points |
                                         update_JxW_values);

      const unsigned int               dofs_per_cell = fe.n_dofs_per_cell();
      const unsigned int               n_q           = quadrature.size();
      const FEValuesExtractors::Vector velocities(0);

      FullMatrix<double>                   cell_matrix(dofs_per_cell, dofs_per_cell);
      FullMatrix<double>                   cell_preconditioner(dofs_per_cell, dofs_per_cell);
      FullMatrix<double>                   cell_laplace(dofs_per_cell, dofs_per_cell);
      Vector<double>                       cell_rhs(dofs_per_cell);
      std::vector<types::global_dof_index> local_dof_indices(dofs_per_cell);
      std::vector<double>                  x_local(dofs_per_cell), h_local(dofs_per_cell),
        w_local(dofs_per_cell);
      std::vector<Vector<double>> force_values(n_q, Vector<double>(dim));

      // Every shape function of the Taylor-Hood element is nonzero in one component only:
      // work with its scalar value and gradient and that component (dim: pressure).
      std::vector<unsigned int> component(dofs_per_cell);
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        component[k] = fe.system_to_component_index(k).first;
      std::vector<double>         phi(dofs_per_cell);
      std::vector<Tensor<1, dim>> grad_phi(dofs_per_cell);

      const double rho           = parameters.density;
      const double mu            = parameters.viscosity;
      const double gamma         = parameters.grad_div;
      const bool   symmetric     = parameters.viscous_form == ViscousForm::symmetric;
      const double a0dt          = form.mass_coefficient;
      const bool   has_traction  = !boundary_conditions.traction().empty();
      const double schur_scaling = 1.0 / (mu + gamma);
      const bool   transient     = form.use_history && a0dt != 0;
      const bool   need_w =
        form.convection == Convection::oseen || form.convection == Convection::imex;

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && filter(cell))
          {
            fe_values.reinit(cell);
            if (assemble_matrix)
              cell_matrix = 0;
            if (assemble_preconditioner)
              cell_preconditioner = 0;
            if (assemble_pressure_laplace)
              cell_laplace = 0;
            cell_rhs = 0;

            cell->get_dof_indices(local_dof_indices);
            for (unsigned int k = 0; k < dofs_per_cell; ++k)
              {
                x_local[k] = evaluation_point(local_dof_indices[k]);
                if (transient)
                  h_local[k] = history(local_dof_indices[k]);
                if (need_w)
                  w_local[k] = extrapolated(local_dof_indices[k]);
              }
            if (body_force)
              body_force->vector_value_list(fe_values.get_quadrature_points(), force_values);

            for (unsigned int q = 0; q < n_q; ++q)
              {
                const double JxW = fe_values.JxW(q);
                // the iterate, the history and the convecting velocity at q
                Tensor<1, dim> u, hist, w;
                Tensor<2, dim> grad_u, grad_w;
                double         p = 0;
                for (unsigned int k = 0; k < dofs_per_cell; ++k)
                  {
                    phi[k]               = fe_values.shape_value(k, q);
                    grad_phi[k]          = fe_values.shape_grad(k, q);
                    const unsigned int c = component[k];
                    if (c == dim)
                      {
                        p += x_local[k] * phi[k];
                        continue;
                      }
                    u[c] += x_local[k] * phi[k];
                    grad_u[c] += x_local[k] * grad_phi[k];
                    if (transient)
                      hist[c] += h_local[k] * phi[k];
                    if (need_w)
                      {
                        w[c] += w_local[k] * phi[k];
                        grad_w[c] += w_local[k] * grad_phi[k];
                      }
                  }
                const double div_u = trace(grad_u);

                // momentum residual: m . phi + T : grad phi + (gamma div u - p) div phi
                Tensor<1, dim> m;
                if (a0dt != 0)
                  m = rho * a0dt * u + (transient ? rho * hist : Tensor<1, dim>());
                switch (form.convection)
                  {
                    case Convection::newton:
                      m += rho * (grad_u * u);
                      break;
                    case Convection::oseen:
                      m += rho * (grad_u * w);
                      break;
                    case Convection::imex:
                      m += rho * (grad_w * w);
                      break;
                    case Convection::none:
                      break;
                  }
                if (body_force)
                  for (unsigned int d = 0; d < dim; ++d)
                    m[d] -= force_values[q][d];
                const Tensor<2, dim> T             = symmetric ?
                                                       Tensor<2, dim>(mu * (grad_u + transpose(grad_u))) :
                                                       Tensor<2, dim>(mu * grad_u);
                const double         pressure_term = gamma * div_u - p;

                for (unsigned int i = 0; i < dofs_per_cell; ++i)
                  {
                    const unsigned int c = component[i];
                    cell_rhs(i) -= (c == dim ? -div_u * phi[i] :
                                               m[c] * phi[i] + T[c] * grad_phi[i] +
                                                 pressure_term * grad_phi[i][c]) *
                                   JxW;
                  }

                if (!assemble_matrix)
                  continue;
                if (assemble_pressure_laplace) // diag(M_u, L_p)
                  for (unsigned int i = 0; i < dofs_per_cell; ++i)
                    for (unsigned int j = 0; j < dofs_per_cell; ++j)
                      if (component[i] == component[j])
                        cell_laplace(i, j) +=
                          (component[i] == dim ? grad_phi[i] * grad_phi[j] : phi[i] * phi[j]) *
                          JxW;
                for (unsigned int j = 0; j < dofs_per_cell; ++j)
                  {
                    const unsigned int cj = component[j];
                    if (cj == dim) // pressure trial function: -p div(phi_i)
                      {
                        for (unsigned int i = 0; i < dofs_per_cell; ++i)
                          if (component[i] < dim)
                            cell_matrix(i, j) -= phi[j] * grad_phi[i][component[i]] * JxW;
                          else if (assemble_preconditioner)
                            cell_preconditioner(i, j) += schur_scaling * phi[i] * phi[j] * JxW;
                        continue;
                      }
                    // velocity trial function e_cj phi_j: the part of the momentum
                    // operator that is the same for every test component ...
                    double diagonal = rho * a0dt * phi[j];
                    if (form.convection == Convection::newton)
                      diagonal += rho * (u * grad_phi[j]);
                    else if (form.convection == Convection::oseen)
                      diagonal += rho * (w * grad_phi[j]);
                    for (unsigned int i = 0; i < dofs_per_cell; ++i)
                      {
                        const unsigned int ci = component[i];
                        if (ci == dim) // continuity: -q div(v)
                          {
                            cell_matrix(i, j) -= grad_phi[j][cj] * phi[i] * JxW;
                            continue;
                          }
                        double a_ij = gamma * grad_phi[j][cj] * grad_phi[i][ci];
                        if (ci == cj)
                          a_ij += diagonal * phi[i] + mu * (grad_phi[j] * grad_phi[i]);
                        if (symmetric)
                          a_ij += mu * grad_phi[j][ci] * grad_phi[i][cj];
                        if (form.convection == Convection::newton)
                          a_ij += rho * grad_u[ci][cj] * phi[j] * phi[i];
                        cell_matrix(i, j) += a_ij * JxW;
                        if (assemble_preconditioner)
                          cell_preconditioner(i, j) += a_ij * JxW;
                      }
                  }
              }

            if (has_traction)
              for (const auto f : cell->face_indices())
                if (cell->face(f)->at_boundary())
                  if (const auto *h =
                        boundary_conditions.traction_on(cell->face(f)->boundary_id()))
                    {
                      fe_face_values.reinit(cell, f);
                      for (unsigned int q = 0; q < fe_face_values.n_quadrature_points; ++q)
                        {
                          Tensor<1, dim> traction;
                          for (unsigned int d = 0; d < dim; ++d)
                            traction[d] = h->value(fe_face_values.quadrature_point(q), d);
                          for (unsigned int i = 0; i < dofs_per_cell; ++i)
                            cell_rhs(i) += traction * fe_face_values[velocities].value(i, q) *
                                           fe_face_values.JxW(q);
                        }
                    }

            action(local_dof_indices, cell_rhs, cell_matrix, cell_preconditioner, cell_laplace);
          }
    }



    template <int dim>
    void
    NavierStokes<dim>::assemble(const StepForm &form, const bool assemble_matrix)
    {
      TimerOutput::Scope scope(timer,
                               assemble_matrix ? "fluid: assemble matrix and residual" :
                                                 "fluid: assemble residual");
      const bool         assemble_preconditioner =
        assemble_matrix && parameters.linear_solver == LinearSolver::fgmres;
      const bool assemble_pressure_laplace =
        assemble_preconditioner && form.mass_coefficient != 0;
      if (assemble_matrix)
        system_matrix = 0;
      if (assemble_preconditioner)
        preconditioner_matrix = 0;
      if (assemble_pressure_laplace)
        pressure_laplace_matrix = 0;
      system_rhs = 0;

      cell_loop(
        form,
        assemble_matrix,
        [](const auto &) { return true; },
        [&](const std::vector<types::global_dof_index> &dofs,
            const Vector<double>                       &cell_rhs,
            const FullMatrix<double>                   &cell_matrix,
            const FullMatrix<double>                   &cell_preconditioner,
            const FullMatrix<double>                   &cell_laplace) {
          if (assemble_matrix)
            zero_constraints.distribute_local_to_global(
              cell_matrix, cell_rhs, dofs, system_matrix, system_rhs);
          else
            zero_constraints.distribute_local_to_global(cell_rhs, dofs, system_rhs);
          if (assemble_preconditioner)
            zero_constraints.distribute_local_to_global(cell_preconditioner,
                                                        dofs,
                                                        preconditioner_matrix);
          if (assemble_pressure_laplace)
            pressure_laplace_constraints.distribute_local_to_global(cell_laplace,
                                                                    dofs,
                                                                    pressure_laplace_matrix);
        });

      if (assemble_matrix)
        system_matrix.compress(VectorOperation::add);
      if (assemble_preconditioner)
        preconditioner_matrix.compress(VectorOperation::add);
      if (assemble_pressure_laplace)
        pressure_laplace_matrix.compress(VectorOperation::add);
      if (nodal_force)
        add_condensed(*nodal_force, 1, system_rhs);
      if (added_operator)
        {
          // -R gains -L x at the iterate (which satisfies the step's constraints)
          VectorType &x = added_work[0];
          VectorType &y = added_work[1];
          x             = evaluation_point;
          y             = 0;
          added_operator->vmult_add(y, x);
          add_condensed(y, -1, system_rhs);
        }
      system_rhs.compress(VectorOperation::add);
    }



    template <int dim>
    void
    NavierStokes<dim>::add_condensed(const VectorType &b,
                                     const double      factor,
                                     VectorType       &dst) const
    {
      // condensed like the cell terms: a hanging node's share goes to its masters (which
      // another rank may own: the additions are sent by the caller's compress()), a
      // Dirichlet DoF's is dropped
      std::vector<types::global_dof_index> rows;
      std::vector<double>                  values;
      for (const auto i : locally_owned_dofs)
        {
          const double value = factor * b[i];
          if (value == 0)
            continue;
          if (!zero_constraints.is_constrained(i))
            {
              rows.push_back(i);
              values.push_back(value);
            }
          else if (const auto *entries = zero_constraints.get_constraint_entries(i))
            for (const auto &[j, weight] : *entries)
              {
                rows.push_back(j);
                values.push_back(weight * value);
              }
        }
      dst.add(rows, values);
    }



    template <int dim>
    void
    NavierStokes<dim>::set_added_operator(const lac::AddedOperator      *op,
                                          const lac::AddedOperatorSolve &settings)
    {
      IFEM_CHECK_INPUT(op == nullptr || parameters.linear_solver == LinearSolver::direct,
                       "Fluid/Linear solver: an operator added to the fluid's equations "
                       "(the semi-implicit IFEM coupling) needs the direct solver");
      if ((op == nullptr) != (added_operator == nullptr))
        {
          matrix_is_factorised = false; // the next step factorises what it needs
          added_statistics     = AddedOperatorStatistics();
          if (op == nullptr)
            {
              coupled_solver.reset();
              coupled_matrix.clear();
            }
        }
      added_operator              = op;
      added_solve                 = settings;
      coupled_factorisation_stale = true;
      if (op != nullptr && settings.capacitance && op->n_factor_rows() > 0)
        {
          if (!capacitance)
            capacitance =
              std::make_unique<lac::CapacitanceSolver>(zero_constraints,
                                                       parameters.direct_solver_package,
                                                       timer);
        }
      else
        capacitance.reset();
    }



    template <int dim>
    void
    NavierStokes<dim>::apply_added_operator(VectorType &dst, const VectorType &src) const
    {
      VectorType &x = added_work[0];
      VectorType &y = added_work[1];
      x             = src;
      zero_constraints.distribute(x); // hanging nodes from their masters, Dirichlet 0
      y = 0;
      added_operator->vmult_add(y, x);
      add_condensed(y, 1, dst);
      dst.compress(VectorOperation::add);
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
    void
    NavierStokes<dim>::factorise_with_added_operator()
    {
      TimerOutput::Scope scope(timer, "fluid: factorise J + L (direct)");
      Timer              clock;
      coupled_solver.reset(); // MUMPS refers to the matrix until it is destroyed
      // the blocks' rows may be owned by another rank: the pattern and the matrix take them
      // on the rows this rank can see
      TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs,
                                                 locally_owned_dofs,
                                                 locally_relevant_dofs,
                                                 mpi_communicator);
      make_system_sparsity(sparsity);
      added_operator->for_each_block([&](const std::vector<types::global_dof_index> &rows,
                                         const std::vector<types::global_dof_index> &columns,
                                         const FullMatrix<double> &) {
        zero_constraints.add_entries_local_to_global(rows, columns, sparsity, false);
      });
      sparsity.compress();
      coupled_matrix.reinit(sparsity);
      coupled_matrix.add(1.0, system_matrix);
      added_operator->for_each_block([&](const std::vector<types::global_dof_index> &rows,
                                         const std::vector<types::global_dof_index> &columns,
                                         const FullMatrix<double>                   &block) {
        zero_constraints.distribute_local_to_global(block, rows, columns, coupled_matrix);
      });
      coupled_matrix.compress(VectorOperation::add);

      coupled_control = std::make_unique<SolverControl>(1, 0);
      coupled_solver  = std::make_unique<TrilinosWrappers::SolverDirect>(
        *coupled_control,
        TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                       parameters.direct_solver_package));
      coupled_solver->initialize(coupled_matrix);
      coupled_factorisation_stale = false;
      factorisation_time          = clock.wall_time();
      extra_iteration_time        = 0;
      ++added_statistics.factorisations;
      added_statistics.nonzeros = coupled_matrix.n_nonzero_elements();
    }



    template <int dim>
    void
    NavierStokes<dim>::solve_with_added_operator(VectorType &update, const VectorType &rhs)
    {
      bool fresh = false; // the factorisation is of this very system
      // after a solve whose old factorisation failed, this one does not try it either
      const bool after_failure = last_stale_solve_failed;
      last_stale_solve_failed  = false;
      if (coupled_factorisation_stale || !coupled_solver || after_failure)
        {
          factorise_with_added_operator();
          fresh = true;
        }

      const auto op = [&](VectorType &dst, const VectorType &src) {
        system_matrix.vmult(dst, src);
        apply_added_operator(dst, src);
      };
      const auto preconditioner = [&](VectorType &dst, const VectorType &src) {
        coupled_solver->solve(dst, src);
      };
      // The tolerance is relative to the size of the equations, ||(J + L) x|| at the step's
      // start iterate, not to the right-hand side, which tends to zero as the flow settles
      // (the extrapolated start is then almost the solution)
      VectorType &x   = added_work[2];
      VectorType &lhs = added_work[3];
      x               = evaluation_point;
      op(lhs, x);
      const double tolerance =
        added_solve.relative_tolerance * std::max(lhs.l2_norm(), rhs.l2_norm());

      const bool automatic = added_solve.refactorisation_iterations == 0;
      Timer      solve_clock;
      while (true)
        {
          // With the automatic rule, a solve with an old factorisation stops when its
          // iterations would cost more than three new factorisations (and is then
          // repeated with a new one)
          unsigned int limit = added_solve.max_iterations;
          if (automatic && !fresh && iteration_time_estimate > 0)
            limit = std::min<unsigned int>(limit,
                                           iterations_after_factorisation + 1 +
                                             3 * factorisation_time / iteration_time_estimate);
          SolverControl           control(limit, tolerance);
          SolverGMRES<VectorType> gmres(control,
                                        SolverGMRES<VectorType>::AdditionalData(limit + 2,
                                                                                true));
          update = 0;
          try
            {
              solve_clock.restart();
              TimerOutput::Scope scope(timer, "fluid: GMRES on J + L");
              gmres.solve(FunctionOperator<decltype(op)>(op),
                          update,
                          rhs,
                          FunctionOperator<decltype(preconditioner)>(preconditioner));
              last_linear_iterations = control.last_step();
              break;
            }
          catch (const SolverControl::NoConvergence &e)
            {
              if (fresh)
                throw RunAborted(
                  "fluid: GMRES on the system with the added operator (the semi-implicit "
                  "coupling) did not converge in " +
                  std::to_string(e.last_step) +
                  " iterations with a fresh factorisation "
                  "(residual " +
                  std::to_string(e.last_residual) + ") at t = " + std::to_string(current_time));
              // the factorisation is too old: renew it and try once more
              factorise_with_added_operator();
              fresh                   = true;
              last_stale_solve_failed = true;
              continue;
            }
        }
      ++added_statistics.solves;
      added_statistics.iterations += last_linear_iterations;
      added_statistics.max_iterations =
        std::max(added_statistics.max_iterations, last_linear_iterations);
      // When to factorise again: after a fixed number of iterations, or (automatic) when
      // the iterations the solves took beyond those of the first solve after the
      // factorisation have cost as much as the factorisation did
      if (last_linear_iterations > 0)
        iteration_time_estimate = solve_clock.wall_time() / last_linear_iterations;
      if (fresh)
        iterations_after_factorisation = last_linear_iterations;
      else
        extra_iteration_time +=
          iteration_time_estimate *
          (double(last_linear_iterations) - double(iterations_after_factorisation));
      if (automatic ? extra_iteration_time > factorisation_time :
                      last_linear_iterations > added_solve.refactorisation_iterations)
        coupled_factorisation_stale = true;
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



    /*
     * The force on a boundary from the residual of the discrete momentum equation
     * (Babuska-Miller / "volume" form): with w the finite element function that is e_c on the
     * velocity DoFs of the boundary and 0 elsewhere, F_c = -R(v, p; w), R the residual the
     * time step solved (same cell loop), evaluated at the accepted solution. This is the
     * force of the fluid on the body for the discrete solution; it converges like the
     * energy error squared, faster than the surface integral of sigma n.
     */
    template <int dim>
    Tensor<1, dim>
    NavierStokes<dim>::boundary_force(const types::boundary_id id) const
    {
      // The mesh is fixed: find once the velocity DoFs (per component) on the faces of
      // boundary id, on all cells this rank sees, and the owned cells that hold any of them.
      auto &data = boundary_force_data[id];
      if (!data.initialised)
        {
          std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (!cell->is_artificial())
              for (const auto f : cell->face_indices())
                if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
                  {
                    cell->face(f)->get_dof_indices(face_dofs);
                    for (unsigned int i = 0; i < face_dofs.size(); ++i)
                      {
                        const unsigned int c = fe.face_system_to_component_index(i).first;
                        if (c < dim)
                          data.dofs[c].insert(face_dofs[i]);
                      }
                  }
          std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                cell->get_dof_indices(dofs);
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  {
                    const unsigned int c = fe.system_to_component_index(i).first;
                    if (c < dim && data.dofs[c].count(dofs[i]) > 0)
                      {
                        data.cells.insert(cell->active_cell_index());
                        break;
                      }
                  }
              }
          data.initialised = true;
        }
      const auto &on_boundary      = data.dofs;
      const auto  touches_boundary = [&](const auto &cell) {
        return data.cells.count(cell->active_cell_index()) > 0;
      };

      Tensor<1, dim> force;
      cell_loop(last_form,
                false,
                touches_boundary,
                [&](const std::vector<types::global_dof_index> &cell_dofs,
                    const Vector<double>                       &cell_rhs, // = -R
                    const FullMatrix<double> &,
                    const FullMatrix<double> &,
                    const FullMatrix<double> &) {
                  for (unsigned int i = 0; i < cell_dofs.size(); ++i)
                    {
                      const unsigned int c = fe.system_to_component_index(i).first;
                      if (c < dim && on_boundary[c].count(cell_dofs[i]) > 0)
                        force[c] += cell_rhs(i);
                    }
                });
      for (unsigned int d = 0; d < dim; ++d)
        force[d] = Utilities::MPI::sum(force[d], mpi_communicator);
      return force;
    }



    template <int dim>
    void
    NavierStokes<dim>::factorise_or_prepare()
    {
      if (parameters.linear_solver == LinearSolver::direct)
        {
          TimerOutput::Scope scope(timer, "fluid: factorise (direct)");
          direct_control = std::make_unique<SolverControl>(1, 0);
          direct_solver  = std::make_unique<TrilinosWrappers::SolverDirect>(
            *direct_control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           parameters.direct_solver_package));
          direct_solver->initialize(system_matrix);
        }
      else
        {
          TimerOutput::Scope                                scope(timer, "fluid: build AMG");
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = false;
          data.higher_order_elements = true;
          data.smoother_sweeps       = 2;
          data.aggregation_threshold = 0.02;
          std::vector<std::vector<bool>> modes;
          DoFTools::extract_constant_modes(dof_handler, ComponentMask(dim + 1, true), modes);
          data.constant_modes = modes;
          amg                 = std::make_unique<TrilinosWrappers::PreconditionAMG>();
          amg->initialize(preconditioner_matrix, data);
          if (factorised_coefficient_for_laplace != 0)
            {
              if (!laplace_amg) // L_p and M_u do not change with the step
                {
                  TrilinosWrappers::PreconditionAMG::AdditionalData ldata;
                  ldata.elliptic              = true;
                  ldata.higher_order_elements = true;
                  ldata.constant_modes        = modes;
                  laplace_amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
                  laplace_amg->initialize(pressure_laplace_matrix, ldata);
                }
            }
          else
            laplace_amg.reset();
        }
    }



    template <int dim>
    void
    NavierStokes<dim>::solve_linear(VectorType &update, const VectorType &rhs)
    {
      if (parameters.linear_solver == LinearSolver::direct)
        {
          TimerOutput::Scope scope(timer, "fluid: back-substitute (direct)");
          direct_solver->solve(update, rhs);
        }
      else
        {
          TimerOutput::Scope            scope(timer, "fluid: FGMRES");
          SolverControl                 control(parameters.max_linear_iterations,
                                parameters.linear_relative_tolerance * rhs.l2_norm());
          SolverFGMRES<VectorType>      solver(control,
                                          SolverFGMRES<VectorType>::AdditionalData(100));
          BlockTriangularPreconditioner preconditioner(system_matrix,
                                                       *amg,
                                                       laplace_amg.get(),
                                                       pressure_laplace_constraints,
                                                       parameters.density *
                                                         factorised_coefficient_for_laplace,
                                                       owned_pressure_dofs,
                                                       locally_owned_dofs,
                                                       mpi_communicator);
          update = 0;
          try
            {
              solver.solve(system_matrix, update, rhs, preconditioner);
              last_linear_iterations = control.last_step();
            }
          catch (const SolverControl::NoConvergence &e)
            {
              throw RunAborted("fluid: FGMRES did not converge in " +
                               std::to_string(e.last_step) + " iterations (residual " +
                               std::to_string(e.last_residual) +
                               "); raise Fluid/Max linear iterations or use the direct solver");
            }
        }
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::newton(const StepForm &form, const bool stokes_start)
    {
      VectorType &update                = work[0];
      VectorType &iterate               = work[1];
      const bool  nonlinear             = form.convection == Convection::newton;
      double      first_newton_residual = -1;

      for (unsigned int it = 0; it <= parameters.max_nonlinear_iterations; ++it)
        {
          StepForm this_form = form;
          if (stokes_start && it == 0)
            this_form.convection = Convection::none;

          // The matrix depends on the iterate only with Newton, on the step with Oseen.
          const bool matrix_changes = this_form.convection == Convection::newton ||
                                      this_form.convection == Convection::oseen ||
                                      !matrix_is_factorised ||
                                      factorised_coefficient != this_form.mass_coefficient ||
                                      factorised_convection != this_form.convection;

          assemble(this_form, matrix_changes);
          last_residual_norm = system_rhs.l2_norm();
          if (!std::isfinite(last_residual_norm))
            throw RunAborted("fluid: the residual is not finite in the step after t = " +
                             std::to_string(current_time));

          if (this_form.convection == Convection::newton && first_newton_residual < 0)
            first_newton_residual = last_residual_norm;
          if (this_form.convection == Convection::newton &&
              (last_residual_norm < parameters.nonlinear_tolerance ||
               last_residual_norm <
                 parameters.nonlinear_relative_tolerance * first_newton_residual))
            {
              last_form = form;
              return it;
            }
          if (it == parameters.max_nonlinear_iterations)
            break;

          if (matrix_changes)
            {
              factorised_coefficient_for_laplace = this_form.mass_coefficient;
              if (added_operator)
                {
                  // J + L is factorised when needed, J only when it stays
                  coupled_factorisation_stale = true;
                  if (capacitance)
                    capacitance->clear();
                }
              else
                factorise_or_prepare();
              matrix_is_factorised   = true;
              factorised_coefficient = this_form.mass_coefficient;
              factorised_convection  = this_form.convection;
            }
          // The exact capacitance solve pays off once J stays the same from step to step
          // (the steps with a new J, e.g. the first two of BDF2, use GMRES on J + L)
          if (added_operator && capacitance && !matrix_changes &&
              added_operator->n_factor_rows() > 0)
            {
              if (!capacitance->is_factorised())
                capacitance->factorise(system_matrix);
              const unsigned int n_columns = capacitance->n_columns();
              capacitance->solve(*added_operator,
                                 update,
                                 system_rhs,
                                 added_solve.capacitance_space);
              ++added_statistics.capacitance_solves;
              if (capacitance->last_solve_space() == lac::CapacitanceSpace::fluid_band)
                ++added_statistics.capacitance_band_solves;
              added_statistics.capacitance_size = capacitance->last_system_size();
              added_statistics.capacitance_columns += capacitance->n_columns() - n_columns;
              last_linear_iterations = 0;
            }
          else if (added_operator)
            solve_with_added_operator(update, system_rhs);
          else
            solve_linear(update, system_rhs);
          zero_constraints.distribute(update);

          iterate = evaluation_point;
          iterate += update;
          evaluation_point = iterate;

          if (!nonlinear) // one solve is exact for the linear schemes
            {
              last_form = form;
              return 1;
            }
        }
      throw RunAborted("fluid: Newton did not converge in " +
                       std::to_string(parameters.max_nonlinear_iterations) +
                       " iterations at t = " + std::to_string(current_time) +
                       " (last residual " + std::to_string(last_residual_norm) +
                       "); reduce the time step or raise Fluid/Max nonlinear iterations");
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::solve_steady()
    {
      boundary_conditions.set_time(current_time);
      if (body_force)
        body_force->set_time(current_time);
      make_constraints();
      VectorType owned(locally_owned_dofs, mpi_communicator);
      owned = present_solution;
      current_constraints.distribute(owned);
      evaluation_point = owned;

      StepForm form;
      form.mass_coefficient = 0;
      form.convection       = parameters.convection;
      form.use_history      = false;
      const unsigned int its =
        newton(form, form.convection == Convection::newton /*Stokes initial guess*/);
      check_finite(evaluation_point, current_time);
      present_solution = evaluation_point;
      old_solution     = evaluation_point;
      accept_solution();
      return its;
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::advance(const double dt)
    {
      Assert(dt > 0, ExcMessage("the time step must be positive"));
      const double new_time = current_time + dt;
      boundary_conditions.set_time(new_time);
      if (body_force)
        body_force->set_time(new_time);
      if (boundary_conditions.dirichlet_is_time_dependent() || n_steps_taken == 0)
        {
          TimerOutput::Scope scope(timer, "fluid: boundary values");
          make_constraints();
        }

      // BDF coefficients (variable step) and the extrapolation of the same order
      // BDF2 after the backward Euler start step(s) (set_impulsive_start_steps())
      const bool bdf2 = parameters.time_scheme == TimeScheme::bdf2 &&
                        n_steps_taken >= backward_euler_start_steps();
      double a0 = 1, a1 = -1, a2 = 0, e1 = 1, e2 = 0;
      if (bdf2)
        {
          const double omega = dt / last_dt;
          a0                 = (1 + 2 * omega) / (1 + omega);
          a1                 = -(1 + omega);
          a2                 = omega * omega / (1 + omega);
          e1                 = 1 + omega;
          e2                 = -omega;
        }

      // history = (a1 v^n + a2 v^n-1) / dt, extrapolated = e1 v^n + e2 v^n-1
      VectorType &owned     = work[0];
      VectorType &owned_old = work[1];
      VectorType &h         = work[2];
      owned                 = present_solution;
      owned_old             = old_solution;
      h                     = owned;
      h *= a1 / dt;
      if (a2 != 0)
        h.add(a2 / dt, owned_old);
      history = h;
      owned *= e1;
      if (e2 != 0)
        owned.add(e2, owned_old);
      extrapolated = owned;
      current_constraints.distribute(owned);
      evaluation_point = owned;

      StepForm form;
      form.mass_coefficient  = a0 / dt;
      form.convection        = parameters.convection;
      form.use_history       = true;
      const unsigned int its = newton(form, false);
      check_finite(evaluation_point, new_time);
      if (parameters.convection == Convection::imex && parameters.imex_cfl_limit > 0)
        {
          // above the limit and growing by more than 10 % in a step: the growth of an
          // instability (a stable run at a large CFL number, which viscosity allows, keeps
          // it steady)
          const double cfl = cfl_of(evaluation_point, dt);
          if (n_steps_taken > 0 && cfl > parameters.imex_cfl_limit && cfl > 1.1 * last_cfl)
            {
              std::ostringstream message;
              message << "fluid: the CFL number grew from " << std::setprecision(3) << last_cfl
                      << " to " << cfl << " in the step to t = " << new_time
                      << ", above Fluid/IMEX CFL limit = " << parameters.imex_cfl_limit
                      << ": the run is unstable (the explicit IMEX convection, or the "
                         "coupling of an immersed solid). Use a smaller time step or "
                         "Fluid/Convection = oseen";
              throw RunAborted(message.str());
            }
          last_cfl = cfl;
        }

      old_solution     = present_solution;
      present_solution = evaluation_point;
      last_dt          = dt;
      current_time     = new_time;
      ++n_steps_taken;
      accept_solution();
      return its;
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
