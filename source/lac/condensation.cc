#include <deal.II/base/mpi.h>

#include <ifem/lac/condensation.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace ifem
{
  namespace lac
  {
    void
    add_condensed(const AffineConstraints<double>     &constraints,
                  const IndexSet                      &owned,
                  const TrilinosWrappers::MPI::Vector &b,
                  const double                         factor,
                  TrilinosWrappers::MPI::Vector       &dst)
    {
      std::vector<types::global_dof_index> rows;
      std::vector<double>                  values;
      for (const auto i : owned)
        {
          const double value = factor * b[i];
          if (value == 0)
            continue;
          if (!constraints.is_constrained(i))
            {
              rows.push_back(i);
              values.push_back(value);
            }
          else if (const auto *entries = constraints.get_constraint_entries(i))
            for (const auto &[j, weight] : *entries)
              {
                rows.push_back(j);
                values.push_back(weight * value);
              }
        }
      dst.add(rows, values);
    }



    SparseRows
    condense_rows(const SparseRows                &P,
                  const AffineConstraints<double> &constraints,
                  const IndexSet                  &owned,
                  const MPI_Comm                   comm)
    {
      // the entries of the owned DoFs, condensed: (row, DoF, weight)
      std::vector<unsigned int>            rows;
      std::vector<types::global_dof_index> dofs;
      std::vector<double>                  weights;
      for (unsigned int i = 0; i < P.n_rows(); ++i)
        for (std::size_t k = P.offsets[i]; k < P.offsets[i + 1]; ++k)
          {
            const auto dof = P.columns[k];
            if (!owned.is_element(dof))
              continue;
            if (!constraints.is_constrained(dof))
              {
                rows.push_back(i);
                dofs.push_back(dof);
                weights.push_back(P.values[k]);
              }
            else if (const auto *entries = constraints.get_constraint_entries(dof))
              for (const auto &[master, c] : *entries) // a Dirichlet DoF has none
                {
                  rows.push_back(i);
                  dofs.push_back(master);
                  weights.push_back(c * P.values[k]);
                }
          }
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        {
          const auto concatenate = [comm](auto &v) {
            auto all = Utilities::MPI::all_gather(comm, v);
            v.clear();
            for (const auto &part : all)
              v.insert(v.end(), part.begin(), part.end());
          };
          concatenate(rows);
          concatenate(dofs);
          concatenate(weights);
        }

      // by row, then by DoF (stable: the sums keep the order of the entries), duplicates
      // summed
      std::vector<std::size_t> order(rows.size());
      for (std::size_t e = 0; e < order.size(); ++e)
        order[e] = e;
      std::stable_sort(order.begin(),
                       order.end(),
                       [&](const std::size_t a, const std::size_t b) {
                         return rows[a] != rows[b] ? rows[a] < rows[b] : dofs[a] < dofs[b];
                       });
      SparseRows   condensed;
      unsigned int row = 0;
      for (const std::size_t e : order)
        {
          for (; row < rows[e]; ++row)
            condensed.end_row();
          if (condensed.columns.size() > condensed.offsets.back() &&
              condensed.columns.back() == dofs[e])
            condensed.values.back() += weights[e];
          else
            condensed.add(dofs[e], weights[e]);
        }
      for (; row < P.n_rows(); ++row)
        condensed.end_row();
      return condensed;
    }
  } // namespace lac
} // namespace ifem
