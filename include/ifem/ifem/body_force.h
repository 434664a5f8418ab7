#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/tensor.h>

#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/ifem_solver.h>

#include <string>
#include <vector>

namespace ifem
{
  /**
   * The force of the fluid on a body made of boundaries of the fluid mesh and the immersed
   * solid attached to them (Turek and Hron's benchmark: the rigid cylinder, a boundary, and
   * the elastic flag, the solid), as one row of a CSV time series per step: the reaction
   * of each boundary (fluid::NavierStokes::boundary_force()), the force on the solid
   * (IFEMSolver::fluid_force_on_solid()), their sum, and the sum's coefficients
   * 2 F / (rho U^2 L). Drag is the x component, lift the y component.
   */
  template <int dim>
  class BodyForce
  {
  public:
    /**
     * @p boundary_ids: the body's boundaries (may be empty: the solid alone); @p density
     * the fluid's, @p velocity and @p length the coefficients' references.
     */
    BodyForce(const std::vector<unsigned int> &boundary_ids,
              const double                     density,
              const double                     velocity,
              const double                     length);

    /** The CSV header: time, F<c>_<id> per boundary, F<c>_solid, F<c>_body, cD, cL (, cZ). */
    std::vector<std::string>
    columns() const;

    /** The row after the solver's last step (collective). */
    std::vector<double>
    evaluate(const double                    time,
             const fluid::NavierStokes<dim> &fluid,
             const IFEMSolver<dim>          &solver) const;

    /** Prints the body's, the boundaries' and the solid's forces of @p row. */
    void
    print(ConditionalOStream &out, const std::vector<double> &row) const;

  private:
    std::vector<unsigned int> boundary_ids;
    double                    coefficient_scale;
  };
} // namespace ifem
