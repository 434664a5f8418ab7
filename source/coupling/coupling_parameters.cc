#include <ifem/base/named_values.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/coupling/fe_kernel.h>
#include <ifem/coupling/peskin_kernel.h>
#include <ifem/coupling/rkpm_kernel.h>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      const NamedValues<ReachField> dilation_fields = {{"per cell", ReachField::per_cell},
                                                       {"continuous", ReachField::continuous}};
      const NamedValues<CouplingParameters::Points> point_choices = {
        {"nodes", CouplingParameters::Points::nodes},
        {"quadrature", CouplingParameters::Points::quadrature}};
    } // namespace



    void
    CouplingParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Coupling");
      {
        prm.add_parameter("Kernel",
                          kernel,
                          "The delta function that interpolates the fluid velocity to the "
                          "solid points and spreads their forces (the same for both). rkpm: "
                          "the paper's reproducing kernel (Eqs. 17-22), exact for linear "
                          "fields on any mesh; peskin: the 4-point function, uniform "
                          "Cartesian grids only; fe: the fluid shape functions of the cell "
                          "holding the point.",
                          Patterns::Selection("rkpm|peskin|fe"));
        prm.add_parameter("Dilation",
                          dilation,
                          "RKPM: the support half-width a of the cubic-spline window, in "
                          "units of the local fluid velocity-node spacing (cell size / "
                          "velocity degree); 1.5 ... 2.5 is usual, below 1 the moment matrix "
                          "becomes singular.",
                          Patterns::Double(0.5, 10));
        dilation_fields.add_parameter(
          prm,
          "Dilation field",
          dilation_field,
          "RKPM: how the half-width a varies between fluid cells. continuous: the Q1 "
          "interpolation of the means of the cells' a at each mesh vertex (hanging vertices "
          "constrained), so that the weights change continuously across refinement levels; "
          "per cell: a of the cell holding the point, so that a point's support (and its "
          "weights) jump where it crosses into a cell of another size (a spike in the "
          "explicit coupling's inertia). Both reproduce linear fields to round-off; on a "
          "uniform mesh they agree.");
        point_choices.add_parameter(
          prm,
          "Points",
          points,
          "Where the solid meets the fluid. nodes: the solid's nodes are the coupling points "
          "(the paper's Eqs. 21-23); quadrature: Gauss points of the solid's cells, Point "
          "density of them per fluid node spacing, the nodal force spread from them as its "
          "L2 projection onto the solid's shape functions and the velocity interpolated to "
          "them projected back onto the nodes (the power and momentum identities hold; "
          "explicit coupling only).");
        prm.add_parameter("Point density",
                          point_density,
                          "Points = quadrature: Gauss points per fluid velocity-node spacing "
                          "where the solid is (on a fixed grid, that of the finest fluid cell "
                          "whose bounding box holds each solid cell's centre; with Mesh "
                          "adaptation, the finest level's) along a solid cell's largest "
                          "extent, per direction; at least degree + 1 per direction in every "
                          "cell.",
                          Patterns::Double(0.1, 20));
      }
      prm.leave_subsection();
    }



    template <int dim>
    std::unique_ptr<Kernel<dim>>
    create_kernel(const CouplingParameters &parameters,
                  const FiniteElement<dim> &velocity_element)
    {
      if (parameters.kernel == "rkpm")
        return std::make_unique<RKPMKernel<dim>>(parameters.dilation,
                                                 velocity_element.degree,
                                                 parameters.dilation_field);
      if (parameters.kernel == "peskin")
        return std::make_unique<PeskinKernel<dim>>(velocity_element.degree);
      return std::make_unique<FEKernel<dim>>(velocity_element);
    }

    template std::unique_ptr<Kernel<2>>
    create_kernel<2>(const CouplingParameters &, const FiniteElement<2> &);
    template std::unique_ptr<Kernel<3>>
    create_kernel<3>(const CouplingParameters &, const FiniteElement<3> &);
  } // namespace coupling
} // namespace ifem
