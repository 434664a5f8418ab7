// NavierStokes: the discrete equations assembled over the cells (the terms of a cell are
// CellAssembler's), and the boundary force computed from the same residual.

#include <ifem/fluid/navier_stokes.h>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      using VectorType = TrilinosWrappers::MPI::Vector;
    } // namespace



    template <int dim>
    template <typename CellFilter, typename CellAction>
    void
    NavierStokes<dim>::cell_loop(const StepForm   &form,
                                 const bool        assemble_matrix,
                                 const CellFilter &filter,
                                 const CellAction &action) const
    {
      CellAssembler<dim> assembler(
        parameters, mapping, fe, boundary_conditions, body_force.get(), form, assemble_matrix);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && filter(cell))
          {
            assembler.assemble(cell, evaluation_point, history, extrapolated);
            action(assembler);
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
        [&](const CellAssembler<dim> &cell) {
          if (assemble_matrix)
            zero_constraints.distribute_local_to_global(
              cell.cell_matrix, cell.cell_rhs, cell.dof_indices, system_matrix, system_rhs);
          else
            zero_constraints.distribute_local_to_global(cell.cell_rhs,
                                                        cell.dof_indices,
                                                        system_rhs);
          if (assemble_preconditioner)
            zero_constraints.distribute_local_to_global(cell.cell_preconditioner,
                                                        cell.dof_indices,
                                                        preconditioner_matrix);
          if (assemble_pressure_laplace)
            pressure_laplace_constraints.distribute_local_to_global(cell.cell_laplace,
                                                                    cell.dof_indices,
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
      if (added_operator) // -R gains -L x at the iterate (which satisfies the constraints)
        added_solver->add_operator(evaluation_point, -1, system_rhs);
      system_rhs.compress(VectorOperation::add);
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
      cell_loop(last_form, false, touches_boundary, [&](const CellAssembler<dim> &cell) {
        for (unsigned int i = 0; i < cell.dof_indices.size(); ++i)
          {
            const unsigned int c = fe.system_to_component_index(i).first;
            if (c < dim && on_boundary[c].count(cell.dof_indices[i]) > 0)
              force[c] += cell.cell_rhs(i); // = -R
          }
      });
      for (unsigned int d = 0; d < dim; ++d)
        force[d] = Utilities::MPI::sum(force[d], mpi_communicator);
      return force;
    }



    template void
    NavierStokes<2>::assemble(const StepForm &, const bool);
    template Tensor<1, 2>
    NavierStokes<2>::boundary_force(const types::boundary_id) const;
    template void
    NavierStokes<3>::assemble(const StepForm &, const bool);
    template Tensor<1, 3>
    NavierStokes<3>::boundary_force(const types::boundary_id) const;
  } // namespace fluid
} // namespace ifem
