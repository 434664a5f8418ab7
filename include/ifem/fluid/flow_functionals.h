#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <ifem/fluid/navier_stokes.h>

#include <string>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    /**
     * What the subsection "Flow functionals" asks for: the boundary ids of the force
     * coefficients, their reference velocity and length, and the pressure points.
     */
    struct FlowFunctionalParameters
    {
      /** Declares the entries, each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      std::vector<unsigned int>        force_ids;
      double                           reference_velocity = 1;
      double                           reference_length   = 1;
      std::vector<std::vector<double>> pressure_points;
      /** IFEM scenes: the force on the body of the force ids and the immersed solid. */
      bool immersed_body_force = false;
    };

    /**
     * The scalar flow quantities a scene asks for, in the subsection "Flow functionals":
     * drag and lift coefficients on boundary ids, c = 2 F / (rho U^2 L) with a reference
     * velocity U and length L (the DFG benchmark's definition), pressures at points and the
     * difference of the first two. evaluate() returns one value per column().
     */
    template <int dim>
    class FlowFunctionals
    {
    public:
      /**
       * The functionals @p parameters ask for. Throws InputError naming the entry when a
       * pressure point does not have dim coordinates or the force coefficients' reference
       * values are not positive.
       */
      explicit FlowFunctionals(const FlowFunctionalParameters &parameters);

      /** True when the scene asked for nothing. */
      bool
      empty() const
      {
        return force_ids.empty() && points.empty();
      }

      /** Column names: `cD_ID`, `cL_ID`, `p_I`, `dp`. */
      std::vector<std::string>
      columns() const;

      std::vector<double>
      evaluate(const NavierStokes<dim> &fluid, const double density) const;

    private:
      std::vector<types::boundary_id> force_ids;
      double                          reference_velocity = 1;
      double                          reference_length   = 1;
      std::vector<Point<dim>>         points;
    };
  } // namespace fluid
} // namespace ifem
