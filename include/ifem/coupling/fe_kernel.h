#pragma once

#include <deal.II/fe/fe.h>

#include <ifem/coupling/kernel.h>

namespace ifem
{
  namespace coupling
  {
    /**
     * The finite-element "delta function": phi_J(x) = N_J(x), the fluid velocity shape
     * functions of the cell that holds x (what deal.II's step-70 and OpenIFEM do). Exact for
     * every polynomial of the velocity space, local to one cell, the cheapest kernel; but
     * only C^0 across cell faces, so a solid point crossing a face sees its weights jump in
     * slope.
     */
    template <int dim>
    class FEKernel : public Kernel<dim>
    {
    public:
      explicit FEKernel(const FiniteElement<dim> &velocity_element);

      std::string
      name() const override
      {
        return "fe";
      }

      /**
       * The cell's k+1 nodes per direction, (k+1)/2 node spacings either side of a point
       * at the cell's centre (k the velocity degree).
       */
      double
      half_width() const override
      {
        return 0.5 * (element.degree + 1);
      }

      Tensor<1, dim>
      reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const override;

      void
      weights(const PointInCell<dim>                       &point,
              const FluidNodes<dim>                        &nodes,
              std::vector<std::pair<unsigned int, double>> &row) const override;

    private:
      const FiniteElement<dim> &element;
    };
  } // namespace coupling
} // namespace ifem
