#pragma once

#include <deal.II/base/conditional_ostream.h>

#include <deal.II/lac/vector.h>

#include <ifem/solid/lagrangian_solid.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  /**
   * The quantities of interest of an immersed solid, as one row of a CSV time series:
   * time, mass-weighted centroid position and velocity, area (2D) or volume (3D) of the
   * current configuration, position and velocity of each tracked node (the leaflet's tip),
   * and optionally the two sides of the power identity.
   */
  template <int dim>
  class SolidQuantities
  {
  public:
    /**
     * @p mass are the solid's lumped nodal masses (per DoF), @p tracked_points reference
     * positions of solid nodes (InputError naming Solid/Tracked points if there is none).
     */
    SolidQuantities(const solid::LagrangianSolid<dim>      &solid,
                    const Vector<double>                   &mass,
                    const std::vector<std::vector<double>> &tracked_points,
                    const bool                              with_power);

    /** The CSV header. */
    std::vector<std::string>
    columns() const;

    /** The row of the solid's current state (collective: the volume is summed). */
    std::vector<double>
    evaluate(const double time, const std::pair<double, double> &power) const;

    /** Prints the centroid, velocity, area change and tracked nodes of @p row. */
    void
    print(ConditionalOStream &out, const std::vector<double> &row) const;

    /** The area or volume change relative to the start, of @p row. */
    double
    volume_change(const std::vector<double> &row) const
    {
      return row[1 + 2 * dim] / initial_volume - 1;
    }

  private:
    const solid::LagrangianSolid<dim> &solid;
    const Vector<double>              &mass;
    std::vector<unsigned int>          tracked;
    bool                               with_power;
    double                             total_mass;
    double                             initial_volume;
  };
} // namespace ifem
