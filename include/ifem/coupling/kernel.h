#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/dofs/dof_handler.h>

#include <ifem/coupling/fluid_nodes.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    /** A solid point as the coupling sees it: where it is and in which fluid cell. */
    template <int dim>
    struct PointInCell
    {
      Point<dim>                                     x;
      Point<dim>                                     x_unit; ///< in the cell's reference frame
      typename DoFHandler<dim>::active_cell_iterator cell;
      unsigned int                                   id; ///< the solid point's index
    };



    /**
     * A discrete delta function: the weights phi_J(x) of the fluid velocity nodes J for a
     * point x, the same for interpolation (Eq. 21: v(x) = sum_J phi_J(x) v_J) and for
     * spreading (Eq. 22: b_J += phi_J(x) F). Implementations: RKPMKernel, PeskinKernel,
     * FEKernel.
     */
    template <int dim>
    class Kernel
    {
    public:
      virtual ~Kernel() = default;

      virtual std::string
      name() const = 0;

      /**
       * Checks at start-up that the kernel can be used on this fluid mesh; throws InputError
       * otherwise (the Peskin kernel on a non-uniform grid).
       */
      virtual void
      check_mesh(const DoFHandler<dim> &dof_handler) const
      {
        (void)dof_handler;
      }

      /**
       * Half-width of a point's support in fluid velocity-node spacings, the same in every
       * direction and cell: the a/2 of the explicit coupling's stability estimate
       * (doc/stability.md).
       */
      virtual double
      half_width() const = 0;

      /**
       * Whether the support's size is the cell's own or continuous across cells
       * (FluidNodes::ReachField); reach() gives the cell's values either way.
       */
      virtual ReachField
      reach_field() const
      {
        return ReachField::per_cell;
      }

      /** Half-width, per direction, of the support of a point in @p cell. */
      virtual Tensor<1, dim>
      reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const = 0;

      /** Checks the node table (e.g. that the nodes lie on a lattice); InputError if not. */
      virtual void
      check_nodes(const FluidNodes<dim> &nodes) const
      {
        (void)nodes;
      }

      /**
       * Appends (node index, phi_J(x)) for every node J with a non-zero weight to @p row.
       * Throws RunAborted naming the point when the weights cannot be computed.
       */
      virtual void
      weights(const PointInCell<dim>                       &point,
              const FluidNodes<dim>                        &nodes,
              std::vector<std::pair<unsigned int, double>> &row) const = 0;
    };
  } // namespace coupling
} // namespace ifem
