#pragma once

#include <ifem/coupling/kernel.h>

namespace ifem
{
  namespace coupling
  {
    /**
     * Peskin's 4-point delta function (Peskin 2002), tensor product of
     *
     *   phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4 r^2)) / 8      |r| < 1
     *   phi(r) = (5 - 2|r| - sqrt(-7 + 12|r| - 4 r^2)) / 8    1 <= |r| < 2
     *
     * with r = (x - x_J)/h in units of the fluid node spacing h (the cell size divided by the
     * velocity degree): phi_J(x) = prod_d phi(r_d). Defined for uniform Cartesian grids only:
     * check_mesh() and check_nodes() stop at start-up on any other mesh. Near a boundary the
     * weights of the missing nodes are lost (sum_J phi_J < 1), as in the immersed boundary
     * method.
     */
    template <int dim>
    class PeskinKernel : public Kernel<dim>
    {
    public:
      explicit PeskinKernel(const unsigned int fluid_degree);

      std::string
      name() const override
      {
        return "peskin";
      }

      void
      check_mesh(const DoFHandler<dim> &dof_handler) const override;

      /** Peskin's four-point function reaches two node spacings either side. */
      double
      half_width() const override
      {
        return 2;
      }

      Tensor<1, dim>
      reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const override;

      void
      check_nodes(const FluidNodes<dim> &nodes) const override;

      void
      weights(const PointInCell<dim>                       &point,
              const FluidNodes<dim>                        &nodes,
              std::vector<std::pair<unsigned int, double>> &row) const override;

      /** The one-dimensional 4-point function phi(r). */
      static double
      phi(const double r);

    private:
      unsigned int           fluid_degree;
      mutable Tensor<1, dim> spacing; ///< node spacing per direction, set by check_mesh()
      mutable Point<dim>     origin;
    };
  } // namespace coupling
} // namespace ifem
