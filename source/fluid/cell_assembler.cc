#include <deal.II/base/quadrature_lib.h>

#include <ifem/fluid/cell_assembler.h>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    CellAssembler<dim>::CellAssembler(const FluidParameters         &parameters,
                                      const Mapping<dim>            &mapping,
                                      const FESystem<dim>           &fe,
                                      const BoundaryConditions<dim> &boundary_conditions,
                                      const FunctionParser<dim>     *body_force,
                                      const StepForm                &form,
                                      const bool                     assemble_matrix)
      : dof_indices(fe.n_dofs_per_cell())
      , cell_rhs(fe.n_dofs_per_cell())
      , boundary_conditions(boundary_conditions)
      , body_force(body_force)
      , form(form)
      , assemble_matrix(assemble_matrix)
      , assemble_preconditioner(assemble_matrix &&
                                parameters.linear_solver == LinearSolver::fgmres)
      , assemble_pressure_laplace(assemble_preconditioner && form.mass_coefficient != 0)
      , rho(parameters.density)
      , mu(parameters.viscosity)
      , gamma(parameters.grad_div)
      , schur_scaling(1.0 / (mu + gamma))
      , a0dt(form.mass_coefficient)
      , symmetric(parameters.viscous_form == ViscousForm::symmetric)
      , has_traction(!boundary_conditions.traction().empty())
      , transient(form.use_history && a0dt != 0)
      , need_w(form.convection == Convection::oseen || form.convection == Convection::imex)
      , fe_values(mapping,
                  fe,
                  QGauss<dim>(parameters.velocity_degree + 1),
                  update_values | update_gradients | update_JxW_values |
                    (body_force ? update_quadrature_points : update_default))
      , fe_face_values(mapping,
                       fe,
                       QGauss<dim - 1>(parameters.velocity_degree + 1),
                       update_values | update_quadrature_points | update_JxW_values)
      , dofs_per_cell(fe.n_dofs_per_cell())
      , component(dofs_per_cell)
      , phi(dofs_per_cell)
      , grad_phi(dofs_per_cell)
      , x_local(dofs_per_cell)
      , h_local(dofs_per_cell)
      , w_local(dofs_per_cell)
      , force_values(fe_values.n_quadrature_points, Vector<double>(dim))
    {
      if (assemble_matrix)
        cell_matrix.reinit(dofs_per_cell, dofs_per_cell);
      if (assemble_preconditioner)
        cell_preconditioner.reinit(dofs_per_cell, dofs_per_cell);
      if (assemble_pressure_laplace)
        cell_laplace.reinit(dofs_per_cell, dofs_per_cell);
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        component[k] = fe.system_to_component_index(k).first;
    }



    template <int dim>
    void
    CellAssembler<dim>::assemble(const typename DoFHandler<dim>::active_cell_iterator &cell,
                                 const TrilinosWrappers::MPI::Vector                  &iterate,
                                 const TrilinosWrappers::MPI::Vector                  &history,
                                 const TrilinosWrappers::MPI::Vector &extrapolated)
    {
      fe_values.reinit(cell);
      if (assemble_matrix)
        cell_matrix = 0;
      if (assemble_preconditioner)
        cell_preconditioner = 0;
      if (assemble_pressure_laplace)
        cell_laplace = 0;
      cell_rhs = 0;

      cell->get_dof_indices(dof_indices);
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        {
          x_local[k] = iterate(dof_indices[k]);
          if (transient)
            h_local[k] = history(dof_indices[k]);
          if (need_w)
            w_local[k] = extrapolated(dof_indices[k]);
        }
      if (body_force)
        body_force->vector_value_list(fe_values.get_quadrature_points(), force_values);

      PointValues values;
      for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
        {
          evaluate(q, values);
          add_residual(q, values);
          if (!assemble_matrix)
            continue;
          if (assemble_pressure_laplace)
            add_pressure_laplace(q);
          add_jacobian(q, values);
        }
      if (has_traction)
        add_traction(cell);
    }



    template <int dim>
    void
    CellAssembler<dim>::evaluate(const unsigned int q, PointValues &values)
    {
      values = PointValues();
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        {
          phi[k]               = fe_values.shape_value(k, q);
          grad_phi[k]          = fe_values.shape_grad(k, q);
          const unsigned int c = component[k];
          if (c == dim)
            {
              values.p += x_local[k] * phi[k];
              continue;
            }
          values.u[c] += x_local[k] * phi[k];
          values.grad_u[c] += x_local[k] * grad_phi[k];
          if (transient)
            values.history[c] += h_local[k] * phi[k];
          if (need_w)
            {
              values.w[c] += w_local[k] * phi[k];
              values.grad_w[c] += w_local[k] * grad_phi[k];
            }
        }
    }



    template <int dim>
    Tensor<1, dim>
    CellAssembler<dim>::momentum_source(const unsigned int q, const PointValues &v) const
    {
      Tensor<1, dim> m;
      // the time derivative: rho (a0/dt u + (a1 v^n + a2 v^n-1)/dt)
      if (a0dt != 0)
        m = rho * a0dt * v.u + (transient ? rho * v.history : Tensor<1, dim>());
      // the convection, as the scheme treats it
      switch (form.convection)
        {
          case Convection::newton:
            m += rho * (v.grad_u * v.u);
            break;
          case Convection::oseen:
            m += rho * (v.grad_u * v.w);
            break;
          case Convection::imex:
            m += rho * (v.grad_w * v.w);
            break;
          case Convection::none:
            break;
        }
      if (body_force)
        for (unsigned int d = 0; d < dim; ++d)
          m[d] -= force_values[q][d];
      return m;
    }



    template <int dim>
    Tensor<2, dim>
    CellAssembler<dim>::viscous_flux(const PointValues &v) const
    {
      return symmetric ? Tensor<2, dim>(mu * (v.grad_u + transpose(v.grad_u))) :
                         Tensor<2, dim>(mu * v.grad_u);
    }



    template <int dim>
    void
    CellAssembler<dim>::add_residual(const unsigned int q, const PointValues &v)
    {
      const double         JxW           = fe_values.JxW(q);
      const double         div_u         = trace(v.grad_u);
      const Tensor<1, dim> m             = momentum_source(q, v);
      const Tensor<2, dim> T             = viscous_flux(v);
      const double         pressure_term = gamma * div_u - v.p;
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        {
          const unsigned int c = component[i];
          cell_rhs(i) -=
            (c == dim ? -div_u * phi[i] :
                        m[c] * phi[i] + T[c] * grad_phi[i] + pressure_term * grad_phi[i][c]) *
            JxW;
        }
    }



    template <int dim>
    void
    CellAssembler<dim>::add_jacobian(const unsigned int q, const PointValues &v)
    {
      const double JxW = fe_values.JxW(q);
      for (unsigned int j = 0; j < dofs_per_cell; ++j)
        {
          const unsigned int cj = component[j];
          if (cj == dim) // pressure trial function: -p div(phi_i)
            {
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                if (component[i] < dim)
                  cell_matrix(i, j) -= phi[j] * grad_phi[i][component[i]] * JxW;
                else if (assemble_preconditioner) // M_p / (mu + gamma)
                  cell_preconditioner(i, j) += schur_scaling * phi[i] * phi[j] * JxW;
              continue;
            }
          // velocity trial function e_cj phi_j: the part of the momentum operator that is
          // the same for every test component (mass, convection by the iterate or by w) ...
          double diagonal = rho * a0dt * phi[j];
          if (form.convection == Convection::newton)
            diagonal += rho * (v.u * grad_phi[j]);
          else if (form.convection == Convection::oseen)
            diagonal += rho * (v.w * grad_phi[j]);
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            {
              const unsigned int ci = component[i];
              if (ci == dim) // continuity: -q div(v)
                {
                  cell_matrix(i, j) -= grad_phi[j][cj] * phi[i] * JxW;
                  continue;
                }
              // ... and the grad-div, viscous and Newton-convection couplings of components
              double a_ij = gamma * grad_phi[j][cj] * grad_phi[i][ci];
              if (ci == cj)
                a_ij += diagonal * phi[i] + mu * (grad_phi[j] * grad_phi[i]);
              if (symmetric)
                a_ij += mu * grad_phi[j][ci] * grad_phi[i][cj];
              if (form.convection == Convection::newton)
                a_ij += rho * v.grad_u[ci][cj] * phi[j] * phi[i];
              cell_matrix(i, j) += a_ij * JxW;
              if (assemble_preconditioner) // A
                cell_preconditioner(i, j) += a_ij * JxW;
            }
        }
    }



    template <int dim>
    void
    CellAssembler<dim>::add_pressure_laplace(const unsigned int q)
    {
      const double JxW = fe_values.JxW(q);
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          if (component[i] == component[j])
            cell_laplace(i, j) +=
              (component[i] == dim ? grad_phi[i] * grad_phi[j] : phi[i] * phi[j]) * JxW;
    }



    template <int dim>
    void
    CellAssembler<dim>::add_traction(const typename DoFHandler<dim>::active_cell_iterator &cell)
    {
      const FEValuesExtractors::Vector velocities(0);
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          if (const auto *h = boundary_conditions.traction_on(cell->face(f)->boundary_id()))
            {
              fe_face_values.reinit(cell, f);
              for (unsigned int q = 0; q < fe_face_values.n_quadrature_points; ++q)
                {
                  Tensor<1, dim> traction;
                  for (unsigned int d = 0; d < dim; ++d)
                    traction[d] = h->value(fe_face_values.quadrature_point(q), d);
                  for (unsigned int i = 0; i < dofs_per_cell; ++i)
                    cell_rhs(i) +=
                      traction * fe_face_values[velocities].value(i, q) * fe_face_values.JxW(q);
                }
            }
    }



    template class CellAssembler<2>;
    template class CellAssembler<3>;
  } // namespace fluid
} // namespace ifem
