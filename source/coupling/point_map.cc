#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <ifem/coupling/point_map.h>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    PointMap<dim>::PointMap(
      const std::vector<std::vector<std::pair<unsigned int, double>>> &rows,
      const std::vector<double>                                       &weights,
      const unsigned int                                               n_nodes)
      : n_solid_nodes(n_nodes)
      , weights(weights)
    {
      AssertDimension(rows.size(), weights.size());
      row_offsets.assign(1, 0);
      DynamicSparsityPattern dsp(n_nodes, n_nodes);
      for (const auto &row : rows)
        {
          for (const auto &[a, N] : row)
            {
              AssertIndexRange(a, n_nodes);
              for (const auto &entry : row)
                dsp.add(a, entry.first);
            }
          entries.insert(entries.end(), row.begin(), row.end());
          row_offsets.push_back(entries.size());
        }
      pattern.copy_from(dsp);
      mass.reinit(pattern);
      for (unsigned int p = 0; p < rows.size(); ++p)
        for (const auto &[a, N_a] : rows[p])
          for (const auto &[b, N_b] : rows[p])
            mass.add(a, b, weights[p] * N_a * N_b);
      mass_inverse.initialize(mass);
    }



    template <int dim>
    std::vector<Point<dim>>
    PointMap<dim>::positions(const std::vector<Point<dim>> &nodes) const
    {
      AssertDimension(nodes.size(), n_solid_nodes);
      std::vector<Point<dim>> points(n_points());
      for (unsigned int p = 0; p < n_points(); ++p)
        for (std::size_t k = row_offsets[p]; k < row_offsets[p + 1]; ++k)
          points[p] += entries[k].second * nodes[entries[k].first];
      return points;
    }



    template <int dim>
    void
    PointMap<dim>::solve_mass(Vector<double> &values) const
    {
      Vector<double> component(n_solid_nodes);
      for (unsigned int c = 0; c < dim; ++c)
        {
          for (unsigned int a = 0; a < n_solid_nodes; ++a)
            component[a] = values[dim * a + c];
          mass_inverse.solve(component);
          for (unsigned int a = 0; a < n_solid_nodes; ++a)
            values[dim * a + c] = component[a];
        }
    }



    template <int dim>
    void
    PointMap<dim>::mass_vmult(const Vector<double> &nodal_values, Vector<double> &result) const
    {
      AssertDimension(nodal_values.size(), dim * n_solid_nodes);
      result.reinit(dim * n_solid_nodes);
      Vector<double> component(n_solid_nodes), product(n_solid_nodes);
      for (unsigned int c = 0; c < dim; ++c)
        {
          for (unsigned int a = 0; a < n_solid_nodes; ++a)
            component[a] = nodal_values[dim * a + c];
          mass.vmult(product, component);
          for (unsigned int a = 0; a < n_solid_nodes; ++a)
            result[dim * a + c] = product[a];
        }
    }



    template <int dim>
    void
    PointMap<dim>::evaluate(const Vector<double> &nodal_values,
                            Vector<double>       &point_values) const
    {
      AssertDimension(nodal_values.size(), dim * n_solid_nodes);
      point_values.reinit(dim * n_points());
      for (unsigned int p = 0; p < n_points(); ++p)
        for (std::size_t k = row_offsets[p]; k < row_offsets[p + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            point_values[dim * p + c] +=
              entries[k].second * nodal_values[dim * entries[k].first + c];
    }



    template <int dim>
    void
    PointMap<dim>::to_points(const Vector<double> &nodal_force,
                             Vector<double>       &point_force) const
    {
      Vector<double> density(nodal_force);
      solve_mass(density);
      evaluate(density, point_force);
      for (unsigned int p = 0; p < n_points(); ++p)
        for (unsigned int c = 0; c < dim; ++c)
          point_force[dim * p + c] *= weights[p];
    }



    template <int dim>
    void
    PointMap<dim>::to_nodes(const Vector<double> &point_values,
                            Vector<double>       &nodal_values) const
    {
      AssertDimension(point_values.size(), dim * n_points());
      nodal_values.reinit(dim * n_solid_nodes);
      for (unsigned int p = 0; p < n_points(); ++p)
        for (std::size_t k = row_offsets[p]; k < row_offsets[p + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            nodal_values[dim * entries[k].first + c] +=
              entries[k].second * weights[p] * point_values[dim * p + c];
      solve_mass(nodal_values);
    }



    template class PointMap<2>;
    template class PointMap<3>;
  } // namespace coupling
} // namespace ifem
