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
     * The scalar flow quantities a scene asks for, in the subsection "Flow functionals":
     * drag and lift coefficients on boundary ids, c = 2 F / (rho U^2 L) with a reference
     * velocity U and length L (the DFG benchmark's definition), pressures at points and the
     * difference of the first two. evaluate() returns one value per column().
     */
    template <int dim>
    class FlowFunctionals
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /** True when the scene asked for nothing. */
      bool
      empty() const
      {
        return force_ids.empty() && points.empty();
      }

      /** Column names: cD_<id>, cL_<id>, p_<i>, dp. */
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
