#pragma once

#include <deal.II/base/point.h>

#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <utility>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    using namespace dealii;

    /**
     * Coupling points other than the solid's own points (its nodes): points p at
     * x_p = sum_a N_pa x_a with weights w_p (e.g. the quadrature points of the solid's cells,
     * N_pa the shape function of node a at p, w_p its JxW in the reference configuration).
     * The solid's nodal values and the points' values are linked by
     *
     *   force at the points:    f_p = w_p sum_a N_pa (M^-1 F)_a         (f = W N M^-1 F)
     *   velocity at the nodes:  U_a = (M^-1 sum_p N_pa w_p v_p)_a       (U = M^-1 N^T W v)
     *
     * with the mass matrix of the same points, M = N^T W N (consistent, SPD when the points
     * integrate it exactly). f is the L2 projection of the nodal force F onto the solid's
     * shape functions, evaluated at the points and weighted; U is the L2 projection of the
     * velocity at the points. The two are transposes: F . U = f . v for all F and v, so the
     * power identity of the coupling holds through the map (and sum_p f_p = sum_a F_a, the
     * momentum identity, since the N_pa sum to one). A linear velocity field is projected
     * exactly.
     *
     * Values are stored dim per point or node (entry dim i + c), the layout of the coupling.
     */
    template <int dim>
    class PointMap
    {
    public:
      /**
       * @p rows[p] lists the (node a, N_pa) of point p, @p weights[p] is w_p; the solid has
       * @p n_nodes nodes. Factorises M.
       */
      PointMap(const std::vector<std::vector<std::pair<unsigned int, double>>> &rows,
               const std::vector<double>                                       &weights,
               const unsigned int                                               n_nodes);

      unsigned int
      n_points() const
      {
        return weights.size();
      }
      unsigned int
      n_nodes() const
      {
        return n_solid_nodes;
      }

      /** The weights w_p. */
      const std::vector<double> &
      get_weights() const
      {
        return weights;
      }

      /** Point @p p's (node a, N_pa), as a range of pointers [first, second). */
      std::pair<const std::pair<unsigned int, double> *,
                const std::pair<unsigned int, double> *>
      row(const unsigned int p) const
      {
        return {entries.data() + row_offsets[p], entries.data() + row_offsets[p + 1]};
      }

      /** The points' mass matrix M = N^T W N (unit density, one component: n_nodes square). */
      const SparseMatrix<double> &
      mass_matrix() const
      {
        return mass;
      }

      /** x_p = sum_a N_pa x_a. */
      std::vector<Point<dim>>
      positions(const std::vector<Point<dim>> &nodes) const;

      /** f = W N M^-1 F (@p nodal_force dim per node, @p point_force dim per point). */
      void
      to_points(const Vector<double> &nodal_force, Vector<double> &point_force) const;

      /** U = M^-1 N^T W v (@p point_values dim per point, @p nodal_values dim per node). */
      void
      to_nodes(const Vector<double> &point_values, Vector<double> &nodal_values) const;

      /**
       * M U = N^T W N U for the nodal values @p nodal_values (dim per node): the mass matrix
       * of the points (unit density) applied to each component. With U the nodes'
       * accelerations, rho_s M U tested through to_points() is rho_s w_p times the
       * acceleration at each point: the inertia of the points themselves.
       */
      void
      mass_vmult(const Vector<double> &nodal_values, Vector<double> &result) const;

      /** The values of the nodal field @p nodal_values at the points: N U. */
      void
      evaluate(const Vector<double> &nodal_values, Vector<double> &point_values) const;

    private:
      /** M^-1 applied to each of the dim components of @p values (dim per node). */
      void
      solve_mass(Vector<double> &values) const;

      unsigned int                                 n_solid_nodes;
      std::vector<std::size_t>                     row_offsets;
      std::vector<std::pair<unsigned int, double>> entries;
      std::vector<double>                          weights;
      SparsityPattern                              pattern;
      SparseMatrix<double>                         mass;
      SparseDirectUMFPACK                          mass_inverse;
    };
  } // namespace coupling
} // namespace ifem
