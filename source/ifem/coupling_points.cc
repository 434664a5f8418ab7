#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <ifem/ifem/coupling_points.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ifem
{
  template <int dim>
  QuadratureCouplingPoints<dim>
  make_quadrature_coupling_points(const solid::LagrangianSolid<dim> &solid,
                                  const double                       fluid_spacing,
                                  const double                       density)
  {
    return make_quadrature_coupling_points(
      solid,
      std::vector<double>(solid.get_triangulation().n_active_cells(), fluid_spacing),
      density);
  }



  template <int dim>
  QuadratureCouplingPoints<dim>
  make_quadrature_coupling_points(const solid::LagrangianSolid<dim> &solid,
                                  const std::vector<double>         &fluid_spacing,
                                  const double                       density)
  {
    AssertDimension(fluid_spacing.size(), solid.get_triangulation().n_active_cells());
    AssertThrow(*std::min_element(fluid_spacing.begin(), fluid_spacing.end()) > 0 &&
                  density > 0,
                ExcMessage("the fluid spacing and the point density must be positive"));
    const auto        &dof_handler = solid.get_dof_handler();
    const auto        &fe          = dof_handler.get_fe();
    const unsigned int fewest      = fe.degree + 1;

    // the node of each solid DoF of component 0
    std::map<types::global_dof_index, unsigned int> node_of_dof;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      node_of_dof[solid.node_dofs(n)[0]] = n;

    QuadratureCouplingPoints<dim> result;
    result.min_per_direction = std::numeric_limits<unsigned int>::max();
    std::map<unsigned int, std::unique_ptr<FEValues<dim>>>    fe_values; // per point count
    std::vector<std::vector<std::pair<unsigned int, double>>> rows;
    std::vector<double>                                       weights;
    std::vector<types::global_dof_index>                      dofs(fe.n_dofs_per_cell());
    unsigned int                                              cell_index = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        const double h      = fluid_spacing[cell_index++];
        const auto   box    = cell->bounding_box();
        double       extent = 0;
        for (unsigned int d = 0; d < dim; ++d)
          extent = std::max(extent, box.side_length(d));
        const unsigned int n =
          std::max(fewest, static_cast<unsigned int>(std::ceil(density * extent / h - 1e-9)));
        result.min_per_direction = std::min(result.min_per_direction, n);
        result.max_per_direction = std::max(result.max_per_direction, n);
        auto &values             = fe_values[n];
        if (!values)
          values = std::make_unique<FEValues<dim>>(solid.get_mapping(),
                                                   fe,
                                                   QGauss<dim>(n),
                                                   update_values | update_JxW_values);
        values->reinit(cell);
        cell->get_dof_indices(dofs);
        for (const unsigned int q : values->quadrature_point_indices())
          {
            std::vector<std::pair<unsigned int, double>> row;
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              if (fe.system_to_component_index(i).first == 0)
                row.emplace_back(node_of_dof.at(dofs[i]), values->shape_value(i, q));
            rows.push_back(std::move(row));
            weights.push_back(values->JxW(q));
          }
      }
    result.map = std::make_shared<coupling::PointMap<dim>>(rows, weights, solid.n_nodes());
    return result;
  }



  template QuadratureCouplingPoints<2>
  make_quadrature_coupling_points(const solid::LagrangianSolid<2> &,
                                  const double,
                                  const double);
  template QuadratureCouplingPoints<3>
  make_quadrature_coupling_points(const solid::LagrangianSolid<3> &,
                                  const double,
                                  const double);
  template QuadratureCouplingPoints<2>
  make_quadrature_coupling_points(const solid::LagrangianSolid<2> &,
                                  const std::vector<double> &,
                                  const double);
  template QuadratureCouplingPoints<3>
  make_quadrature_coupling_points(const solid::LagrangianSolid<3> &,
                                  const std::vector<double> &,
                                  const double);
} // namespace ifem
