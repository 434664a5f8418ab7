#include <ifem/lac/condensation.h>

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
  } // namespace lac
} // namespace ifem
