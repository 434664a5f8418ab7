#pragma once

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/mapping.h>

#include <array>
#include <functional>
#include <unordered_map>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace coupling
  {
    /** Whether a kernel's reach is the cell's own or continuous across cells (FluidNodes). */
    enum class ReachField
    {
      per_cell,  ///< reach(cell) of the cell holding the point
      continuous ///< Q1 interpolation of vertex means of reach(cell)
    };



    /**
     * The fluid velocity nodes a rank needs for the coupling: the support points of the
     * velocity element (components 0 ... dim-1 of the fluid's FESystem), each with its
     * position x_J, its weight dV_J (the lumped velocity mass, integral of N_J) and its dim
     * DoF indices; and, for each locally owned fluid cell, the list of nodes a kernel
     * centred at a point of that cell can reach.
     *
     * The kernel's reach is either the cell's own (ReachField::per_cell: a point's support
     * changes size where it crosses into a cell of another size) or a continuous field
     * (ReachField::continuous): the Q1 interpolation, in the cell's reference coordinates,
     * of values at the mesh vertices, each the mean of the reaches of the cells around the
     * vertex, with hanging vertices constrained to their coarse face, so that the support
     * and the weights change continuously as a point moves across a refinement level.
     *
     * Built once (the fluid mesh is fixed): the rank's own nodes, plus the nodes of other
     * ranks within reach of its cells (exchanged at setup), so that the kernel support may
     * extend beyond the ghost layer. relevant_dofs() is the index set a ghosted fluid vector
     * needs to read (or, writable, to write) every DoF of those nodes.
     */
    template <int dim>
    class FluidNodes
    {
    public:
      /**
       * @p reach(cell) is the half-width, per direction, of the kernel support of a point
       * in the locally owned @p cell (or, with ReachField::continuous, the cell's share of
       * the vertex values); it also sets which nodes of other ranks are imported.
       */
      FluidNodes(const DoFHandler<dim>                                      &dof_handler,
                 const Mapping<dim>                                         &mapping,
                 const std::function<Tensor<1, dim>(
                   const typename DoFHandler<dim>::active_cell_iterator &)> &reach,
                 const ReachField field = ReachField::per_cell);

      unsigned int
      size() const
      {
        return positions.size();
      }

      /** The nodes a point in the locally owned cell with active index @p c may reach. */
      ArrayView<const unsigned int>
      candidates(const unsigned int c) const
      {
        return {cell_nodes.data() + cell_offsets[c], cell_offsets[c + 1] - cell_offsets[c]};
      }

      /**
       * The largest kernel reach of a point in the locally owned cell with active index
       * @p c (the candidates cover it).
       */
      const Tensor<1, dim> &
      reach(const unsigned int c) const
      {
        return cell_reach[c];
      }

      /**
       * The kernel's reach at the point of reference coordinates @p x_unit in the locally
       * owned cell with active index @p c: reach(c) with ReachField::per_cell, the
       * interpolated vertex values with ReachField::continuous.
       */
      Tensor<1, dim>
      reach(const unsigned int c, const Point<dim> &x_unit) const;

      /** For the cell with active index @p c: its own velocity nodes, by base index. */
      ArrayView<const unsigned int>
      own_nodes(const unsigned int c) const
      {
        return {own_cell_nodes.data() + c * nodes_per_cell, nodes_per_cell};
      }

      const IndexSet &
      relevant_dofs() const
      {
        return relevant;
      }

      std::vector<Point<dim>>                               positions;
      std::vector<double>                                   weights; ///< dV_J
      std::vector<std::array<types::global_dof_index, dim>> dofs;

    private:
      /** The fluid node of a component-0 velocity DoF. */
      using NodeOfDoF = std::unordered_map<types::global_dof_index, unsigned int>;

      /** The largest kernel reach and cell extent per direction (reach: over all ranks). */
      struct Extents
      {
        Tensor<1, dim> max_reach, max_extent;
      };

      /**
       * Adds the nodes this rank owns (their component-0 DoF is locally owned), with the
       * lumped velocity mass as weights, and the reach of each owned cell.
       */
      void
      add_own_nodes(const DoFHandler<dim>                                      &dof_handler,
                    const Mapping<dim>                                         &mapping,
                    const std::function<Tensor<1, dim>(
                      const typename DoFHandler<dim>::active_cell_iterator &)> &reach,
                    NodeOfDoF                                                  &node_of_dof,
                    Extents                                                    &extents);

      /**
       * ReachField::continuous: the vertex values from the cells' reaches, and the cells'
       * reaches (their maxima) from them. Collective.
       */
      void
      make_reach_continuous(const DoFHandler<dim> &dof_handler, Extents &extents);

      /**
       * Adds the nodes of other ranks within reach of this rank's cells: every rank sends
       * the nodes it owns inside the (expanded) bounding boxes of the others. Collective.
       */
      void
      import_nodes(const DoFHandler<dim> &dof_handler,
                   const Tensor<1, dim>  &max_reach,
                   NodeOfDoF             &node_of_dof);

      /**
       * For each locally owned cell, the nodes within reach of any point of it (found in
       * buckets of about the size of a cell or of the reach) and its own nodes.
       */
      void
      find_candidates(const DoFHandler<dim> &dof_handler,
                      const Mapping<dim>    &mapping,
                      const NodeOfDoF       &node_of_dof,
                      const Extents         &extents);

      IndexSet                    relevant;
      std::vector<unsigned int>   cell_offsets;
      std::vector<unsigned int>   cell_nodes;
      unsigned int                nodes_per_cell = 0;
      std::vector<unsigned int>   own_cell_nodes;
      std::vector<Tensor<1, dim>> cell_reach; ///< computed once, per locally owned cell
      ReachField                  field;
      /** ReachField::continuous: per locally owned cell, the reach at its vertices. */
      std::vector<Tensor<1, dim>> vertex_reach;
    };
  } // namespace coupling
} // namespace ifem
