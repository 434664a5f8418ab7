#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <ifem/lac/block_extraction.h>

#include <array>
#include <cstdlib>
#include <utility>

namespace ifem
{
  namespace lac
  {
    BlockExtraction::BlockExtraction(const IndexSet &owned,
                                     const IndexSet &owned_pressure,
                                     const MPI_Comm  comm)
      : comm(comm)
    {
      unsigned int k = 0;
      for (const auto i : owned)
        {
          const Block b = owned_pressure.is_element(i) ? pressure : velocity;
          local_position[b].push_back(k++);
          monolithic_index[b].push_back(i);
        }

      std::array<types::global_dof_index, 2> offset{{0, 0}};
      for (const unsigned int b : {0u, 1u})
        {
          const auto counts = Utilities::MPI::all_gather(
            comm, static_cast<types::global_dof_index>(local_position[b].size()));
          const unsigned int      rank  = Utilities::MPI::this_mpi_process(comm);
          types::global_dof_index total = 0;
          for (unsigned int r = 0; r < counts.size(); ++r)
            {
              if (r == rank)
                offset[b] = total;
              total += counts[r];
            }
          owned_block[b] = IndexSet(total);
          owned_block[b].add_range(offset[b], offset[b] + local_position[b].size());
          owned_block[b].compress();
        }

      // the block numbers of the owned DoFs: +(n + 1) velocity, -(n + 1) pressure (exact in
      // a double up to 2^53); extract() imports those of a matrix's columns
      codes.reinit(owned, comm);
      for (const unsigned int b : {0u, 1u})
        for (unsigned int j = 0; j < local_position[b].size(); ++j)
          codes.begin()[local_position[b][j]] =
            (b == velocity ? 1.0 : -1.0) * static_cast<double>(offset[b] + j + 1);
    }



    void
    BlockExtraction::extract(const TrilinosWrappers::SparseMatrix &monolithic,
                             const Block                           b,
                             TrilinosWrappers::SparseMatrix       &compact) const
    {
      const Epetra_CrsMatrix &matrix = monolithic.trilinos_matrix();
      // the block numbers of the matrix's columns (-1: the other block). A column need not
      // be locally relevant: on an adapted mesh the rows a rank receives from another one
      // (condensed through hanging nodes) reach the other rank's masters.
      IndexSet columns_set(monolithic.n());
      for (int c = 0; c < matrix.NumMyCols(); ++c)
        columns_set.add_index(TrilinosWrappers::global_column_index(matrix, c));
      columns_set.add_indices(codes.locally_owned_elements());
      columns_set.compress();
      VectorType column_codes(codes.locally_owned_elements(), columns_set, comm);
      column_codes = codes;
      std::vector<long long> column(matrix.NumMyCols());
      for (int c = 0; c < matrix.NumMyCols(); ++c)
        {
          const auto code = static_cast<long long>(
            column_codes(TrilinosWrappers::global_column_index(matrix, c)));
          column[c] = (code > 0) == (b == velocity) ? std::llabs(code) - 1 : -1;
        }

      const bool                           new_pattern = compact.m() == 0;
      TrilinosWrappers::SparsityPattern    pattern;
      std::vector<types::global_dof_index> columns;
      std::vector<double>                  values;
      if (new_pattern)
        pattern.reinit(owned_block[b], owned_block[b], comm);
      for (int pass = new_pattern ? 0 : 1; pass < 2; ++pass)
        {
          if (pass == 1 && new_pattern)
            {
              pattern.compress();
              compact.reinit(pattern);
            }
          for (unsigned int j = 0; j < local_position[b].size(); ++j)
            {
              int     n       = 0;
              double *entries = nullptr;
              int    *indices = nullptr;
              matrix.ExtractMyRowView(local_position[b][j], n, entries, indices);
              columns.clear();
              values.clear();
              for (int e = 0; e < n; ++e)
                if (column[indices[e]] >= 0)
                  {
                    columns.push_back(column[indices[e]]);
                    values.push_back(entries[e]);
                  }
              const types::global_dof_index row = owned_block[b].nth_index_in_set(j);
              if (pass == 0)
                pattern.add_entries(row, columns.begin(), columns.end());
              else
                compact.set(row, columns.size(), columns.data(), values.data());
            }
        }
      compact.compress(VectorOperation::insert);
    }



    void
    BlockExtraction::gather(const VectorType &monolithic,
                            const Block       b,
                            VectorType       &compact) const
    {
      const double *from = monolithic.begin();
      double       *to   = compact.begin();
      for (unsigned int j = 0; j < local_position[b].size(); ++j)
        to[j] = from[local_position[b][j]];
    }



    void
    BlockExtraction::scatter(const VectorType &compact,
                             const Block       b,
                             VectorType       &monolithic) const
    {
      Assert(!monolithic.has_ghost_elements(), ExcMessage("scatter into a ghosted vector"));
      const double *from = compact.begin();
      double       *to   = monolithic.begin();
      for (unsigned int j = 0; j < local_position[b].size(); ++j)
        to[local_position[b][j]] = from[j];
    }



    std::vector<std::vector<bool>>
    BlockExtraction::restrict_modes(const std::vector<std::vector<bool>> &modes,
                                    const Block                           b) const
    {
      std::vector<std::vector<bool>> restricted;
      for (const auto &mode : modes)
        {
          std::vector<bool> r(local_position[b].size());
          bool              any = false;
          for (unsigned int j = 0; j < r.size(); ++j)
            any |= (r[j] = mode[local_position[b][j]]);
          if (Utilities::MPI::max(static_cast<int>(any), comm) > 0)
            restricted.push_back(std::move(r));
        }
      return restricted;
    }
  } // namespace lac
} // namespace ifem
