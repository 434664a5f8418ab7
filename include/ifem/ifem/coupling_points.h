#pragma once

#include <ifem/coupling/point_map.h>
#include <ifem/solid/lagrangian_solid.h>

#include <memory>
#include <vector>

namespace ifem
{
  /** The solid's quadrature points as coupling points (Coupling/Points = quadrature). */
  template <int dim>
  struct QuadratureCouplingPoints
  {
    std::shared_ptr<const coupling::PointMap<dim>> map;
    unsigned int min_per_direction = 0; ///< Gauss points per direction, the fewest of a cell
    unsigned int max_per_direction = 0; ///< and the most
  };

  /**
   * The Gauss points of each cell of @p solid, as many per direction as give @p density
   * points per @p fluid_spacing (the fluid's velocity-node spacing where the solid is) over
   * the cell's largest extent in the reference configuration, and at least degree + 1 (so
   * that the points integrate the mass matrix exactly and it is invertible); their weights
   * are the JxW of the reference configuration (they sum to the solid's volume). The map
   * (coupling::PointMap) links them to the solid's nodes.
   */
  template <int dim>
  QuadratureCouplingPoints<dim>
  make_quadrature_coupling_points(const solid::LagrangianSolid<dim> &solid,
                                  const double                       fluid_spacing,
                                  const double                       density);

  /**
   * The same with the fluid's spacing given per active cell of the solid (in the order of
   * its active cells; fluid_spacing_at_solid_cells()): each cell gets the points its own
   * spacing asks for.
   */
  template <int dim>
  QuadratureCouplingPoints<dim>
  make_quadrature_coupling_points(const solid::LagrangianSolid<dim> &solid,
                                  const std::vector<double>         &fluid_spacing,
                                  const double                       density);
} // namespace ifem
