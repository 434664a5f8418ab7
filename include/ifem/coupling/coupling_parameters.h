#pragma once

#include <deal.II/base/parameter_handler.h>

#include <deal.II/fe/fe.h>

#include <ifem/coupling/kernel.h>

#include <memory>
#include <string>

namespace ifem
{
  namespace coupling
  {
    /**
     * The coupling from the subsection "Coupling": which delta function, the RKPM dilation
     * in units of the local fluid node spacing (per cell or continuous), and the points
     * at which the solid is coupled (its nodes, or the Gauss points of its cells).
     */
    struct CouplingParameters
    {
      /** Declares the entries of "Coupling", each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      std::string kernel   = "rkpm";
      double      dilation = 2;
      /** RKPM: the dilation per cell or continuous across cells (FluidNodes). */
      ReachField dilation_field = ReachField::continuous;

      /** Where the coupling interpolates and spreads: the solid's nodes or Gauss points. */
      enum class Points
      {
        nodes,
        quadrature
      };
      Points points = Points::nodes;
      /** Quadrature points: at least this many per fluid velocity-node spacing. */
      double point_density = 2;
    };

    /**
     * The kernel the parameters name, for a fluid whose velocity element (the first base
     * element of its FESystem) is @p velocity_element; it must outlive the kernel.
     */
    template <int dim>
    std::unique_ptr<Kernel<dim>>
    create_kernel(const CouplingParameters &parameters,
                  const FiniteElement<dim> &velocity_element);
  } // namespace coupling
} // namespace ifem
