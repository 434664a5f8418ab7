#include <deal.II/base/mpi.h>

#include <ifem/base/input_error.h>
#include <ifem/io/cell_values.h>

#include <sstream>
#include <unordered_map>

namespace ifem
{
  namespace io
  {
    template <int dim>
    std::string
    CellValues<dim>::cell_ids(const DoFHandler<dim> &dof_handler)
    {
      std::string own_cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          own_cells += cell->id().to_string() + " ";
      std::string cells;
      for (const auto &part :
           Utilities::MPI::all_gather(dof_handler.get_communicator(), own_cells))
        cells += part;
      return cells;
    }



    template <int dim>
    std::vector<double>
    CellValues<dim>::store(const DoFHandler<dim>     &dof_handler,
                           const std::vector<double> &all_values)
    {
      const unsigned int                   n = dof_handler.get_fe().n_dofs_per_cell();
      std::vector<types::global_dof_index> dofs(n);
      std::vector<double>                  own_values;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            for (const auto i : dofs)
              own_values.push_back(all_values[i]);
          }
      std::vector<double> values;
      for (const auto &part :
           Utilities::MPI::all_gather(dof_handler.get_communicator(), own_values))
        values.insert(values.end(), part.begin(), part.end());
      return values;
    }



    template <int dim>
    void
    CellValues<dim>::load(const DoFHandler<dim>         &dof_handler,
                          const std::string             &cells,
                          const std::vector<double>     &values,
                          TrilinosWrappers::MPI::Vector &vector)
    {
      const unsigned int                           n = dof_handler.get_fe().n_dofs_per_cell();
      std::unordered_map<std::string, std::size_t> index;
      {
        std::istringstream in(cells);
        std::size_t        k = 0;
        for (std::string id; in >> id; ++k)
          index.emplace(id, k);
      }
      IFEM_CHECK_INPUT(values.size() == index.size() * n,
                       "Checkpoint/Resume: the checkpoint's fluid values (" +
                         std::to_string(values.size()) + ") are not " + std::to_string(n) +
                         " per cell of its " + std::to_string(index.size()) + " cells");
      TrilinosWrappers::MPI::Vector        owned(vector.locally_owned_elements(),
                                          vector.get_mpi_communicator());
      const IndexSet                       owned_dofs = vector.locally_owned_elements();
      std::vector<types::global_dof_index> dofs(n);
      bool                                 all_found = true;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto k = index.find(cell->id().to_string());
            if (k == index.end())
              {
                all_found = false;
                continue;
              }
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < n; ++i)
              if (owned_dofs.is_element(dofs[i]))
                owned[dofs[i]] = values[k->second * n + i];
          }
      IFEM_CHECK_INPUT(!Utilities::MPI::logical_or(!all_found, dof_handler.get_communicator()),
                       "Checkpoint/Resume: a cell of the fluid mesh has no values in the "
                       "checkpoint (the meshes differ)");
      owned.compress(VectorOperation::insert);
      vector = owned;
    }



    template struct CellValues<2>;
    template struct CellValues<3>;
  } // namespace io
} // namespace ifem
