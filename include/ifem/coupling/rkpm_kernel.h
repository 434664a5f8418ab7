#pragma once

#include <ifem/coupling/kernel.h>

namespace ifem
{
  namespace coupling
  {
    /**
     * The reproducing-kernel (RKPM) delta function of the paper, Eqs. 17-22 (Liu, Jun and
     * Zhang 1995): a tensor-product cubic-spline window W_a(y) = w(|y_1|/a_1) w(|y_2|/a_2)
     * (...) with the linear-consistency correction through the moment matrix,
     *
     *   M(x)     = sum_J H(x - x_J) H(x - x_J)^T W_a(x - x_J) dV_J,   H(y) = [1, y/a]
     *   phi_J(x) = H(0)^T M(x)^{-1} H(x - x_J) W_a(x - x_J) dV_J,
     *
     * so that sum_J phi_J(x) = 1 and sum_J phi_J(x) x_J = x to round-off on any grid where
     * M is invertible. The dilation a_d = (Coupling/Dilation) times the local fluid node
     * spacing in direction d (the extent of the point's cell divided by the velocity degree),
     * or, with a continuous dilation field, the Q1 interpolation of its means at the mesh
     * vertices (FluidNodes::ReachField): reproduction holds for any a(x), since the moment
     * matrix is formed with the a of the point, and a continuous a keeps phi continuous
     * where a point crosses into a cell of another size.
     * A moment matrix with a condition number above 1e10 (too few nodes in the support)
     * stops the run with the point's position.
     */
    template <int dim>
    class RKPMKernel : public Kernel<dim>
    {
    public:
      RKPMKernel(const double       dilation,
                 const unsigned int fluid_degree,
                 const ReachField   field = ReachField::per_cell);

      std::string
      name() const override
      {
        return "rkpm";
      }

      /** The dilation: the window reaches a_d = dilation node spacings either side. */
      double
      half_width() const override
      {
        return dilation;
      }

      ReachField
      reach_field() const override
      {
        return field;
      }

      Tensor<1, dim>
      reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const override;

      void
      weights(const PointInCell<dim>                       &point,
              const FluidNodes<dim>                        &nodes,
              std::vector<std::pair<unsigned int, double>> &row) const override;

      /** The cubic-spline window w(z), z >= 0 (support z <= 1). */
      static double
      window(const double z);

    private:
      double       dilation;
      unsigned int fluid_degree;
      ReachField   field;
    };
  } // namespace coupling
} // namespace ifem
