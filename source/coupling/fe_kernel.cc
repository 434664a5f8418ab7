#include <ifem/coupling/fe_kernel.h>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    FEKernel<dim>::FEKernel(const FiniteElement<dim> &velocity_element)
      : element(velocity_element)
    {
    }



    template <int dim>
    Tensor<1, dim>
    FEKernel<dim>::reach(const typename DoFHandler<dim>::active_cell_iterator &) const
    {
      return Tensor<1, dim>();
    }



    template <int dim>
    void
    FEKernel<dim>::weights(const PointInCell<dim>                       &point,
                           const FluidNodes<dim>                        &nodes,
                           std::vector<std::pair<unsigned int, double>> &row) const
    {
      const auto own = nodes.own_nodes(point.cell->active_cell_index());
      for (unsigned int i = 0; i < own.size(); ++i)
        {
          const double N = element.shape_value(i, point.x_unit);
          if (N != 0)
            row.emplace_back(own[i], N);
        }
    }



    template class FEKernel<2>;
    template class FEKernel<3>;
  } // namespace coupling
} // namespace ifem
