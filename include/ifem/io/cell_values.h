#pragma once

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace io
  {
    /**
     * A finite element vector stored cell by cell, so that it can be read back on a mesh
     * with the same active cells whatever its DoF numbering (cell_ids() names the cells,
     * store() gives the values). An adapted mesh that a checkpoint's restart rebuilds from the
     * list of its cells has the checkpoint's cells, but deal.II numbers the DoFs in the order
     * its cells are stored, which depends on the refinement history (where the children of each
     * refinement were put): reading a vector back by DoF index would scramble it.
     */
    template <int dim>
    struct CellValues
    {
      /**
       * The identifiers (CellId) of the active cells, over all ranks, separated by spaces:
       * the order in which store() lists their values. Collective.
       */
      static std::string
      cell_ids(const DoFHandler<dim> &dof_handler);

      /**
       * The values of @p all_values (every entry, in the DoF numbering of @p dof_handler, as
       * io::gather() gives them) on the active cells: each cell's DoF values (DoF handler's
       * cell-local order), cell after cell in the order of cell_ids(). Collective.
       */
      static std::vector<double>
      store(const DoFHandler<dim> &dof_handler, const std::vector<double> &all_values);

      /**
       * Sets the locally owned entries of @p vector from what store() gave for the cells of
       * cell_ids() (@p cells), on a mesh with the same active cells (InputError naming the
       * checkpoint otherwise).
       */
      static void
      load(const DoFHandler<dim>         &dof_handler,
           const std::string             &cells,
           const std::vector<double>     &values,
           TrilinosWrappers::MPI::Vector &vector);
    };
  } // namespace io
} // namespace ifem
