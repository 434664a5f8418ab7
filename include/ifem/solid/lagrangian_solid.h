#pragma once

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/shared_tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <deal.II/numerics/data_out.h>

#include <ifem/base/grid_description.h>
#include <ifem/solid/materials/material.h>
#include <ifem/solid/materials/material_parameters.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  namespace solid
  {
    /**
     * The immersed solid: its own mesh in the reference configuration, a vector FE_Q(k)
     * DoFHandler on it, its material, and the nodal quantities the IFEM step needs (Eq. 23a,
     * signs in doc/solid.md): the lumped mass, the internal force, the artificial-fluid
     * viscous force and the interaction force.
     *
     * The solid is small, so it is replicated: every MPI rank holds the whole mesh (a
     * parallel::shared::Triangulation partitioned with METIS) and every nodal vector in full
     * (dealii::Vector, indexed by DoF). Each rank integrates over the cells it owns and the
     * results are summed over the ranks, so every rank ends with the same nodal values.
     *
     * Nodes: the support points of the FE_Q(k) element; node n has the DoFs
     * node_dofs(n)[c], c = 0..dim-1, and the reference position reference_node(n).
     */
    template <int dim>
    class LagrangianSolid
    {
    public:
      LagrangianSolid(const GridDescription    &grid,
                      const MaterialParameters &material_parameters,
                      const unsigned int        degree,
                      MPI_Comm                  communicator);

      /** @name Sizes and access */
      /** @{ */
      types::global_dof_index
      n_dofs() const
      {
        return dof_handler.n_dofs();
      }
      unsigned int
      n_nodes() const
      {
        return node_to_dofs.size();
      }
      const std::array<types::global_dof_index, dim> &
      node_dofs(const unsigned int n) const
      {
        return node_to_dofs[n];
      }
      const Point<dim> &
      reference_node(const unsigned int n) const
      {
        return reference_nodes[n];
      }
      /** The node at @p X (reference position); InputError naming @p entry if none. */
      unsigned int
      node_at(const Point<dim> &X, const std::string &entry) const;
      /** Current position x = X + u of node @p n. */
      Point<dim>
      current_node(const unsigned int n) const;
      /** The nodes on the boundaries with the ids @p ids (InputError naming @p entry if an
       * id is not a boundary id of the solid mesh). */
      std::vector<unsigned int>
      boundary_nodes(const std::vector<types::boundary_id> &ids, const std::string &entry) const;
      /** The area (2D) or volume (3D) of the current configuration, integral of J dX. */
      double
      current_volume() const;
      /** The smallest and largest cell diameter of the reference mesh. */
      std::pair<double, double>
      cell_size_range() const;

      const parallel::shared::Triangulation<dim> &
      get_triangulation() const
      {
        return triangulation;
      }
      const DoFHandler<dim> &
      get_dof_handler() const
      {
        return dof_handler;
      }
      const Mapping<dim> &
      get_mapping() const
      {
        return mapping;
      }
      const Material<dim> &
      get_material() const
      {
        return *material;
      }
      double
      density() const
      {
        return rho_s;
      }
      const IndexSet &
      locally_owned_dofs() const
      {
        return owned_dofs;
      }
      /** @} */

      /** @name State: nodal displacement u = x - X and velocity, full vectors. */
      /** @{ */
      Vector<double> displacement;
      Vector<double> velocity;
      /** The time used in error messages (an inverted element names it). */
      double time = 0;
      /** What @p time is called in messages ("t", or "load factor" in a static solve). */
      std::string time_label = "t";
      /** @} */

      /** @name The nodal quantities of the IFEM step (design: doc/solid.md) */
      /** @{ */

      /** m_I = integral of rho_s N_I dX, one value per DoF (the node's mass). */
      Vector<double>
      lumped_mass() const;

      /**
       * Internal force f_I = integral over Omega_0 of P(F) : grad_X N_I dX with
       * F = I + grad_X u (the divergence term of Eq. 23a integrated by parts). Stops the run
       * with RunAborted naming the cell and the time when an element inverts (J <= 0).
       */
      void
      internal_force(const Vector<double> &u, Vector<double> &f) const;

      /**
       * The artificial-fluid viscous force integral of P^f : grad_X N_I dX with
       * P^f = J sigma^f F^{-T}, sigma^f = mu (grad_x v + grad_x v^T) (Eq. 23a, the fluid
       * stress on the solid domain; the pressure is continuous through the solid and is
       * not subtracted).
       */
      void
      artificial_fluid_viscous_force(const Vector<double> &u,
                                     const Vector<double> &v,
                                     const double          mu,
                                     Vector<double>       &f) const;

      /**
       * The interaction force of Eq. 23a tested with N_I:
       *
       *   F_I = -(1 - rho/rho_s) m_I (a_I - g) - int P^s : grad N_I + int P^f : grad N_I,
       *
       * given the nodal accelerations @p a, gravity @p g (empty: none), the fluid density
       * @p rho_f and viscosity @p mu_f (0: no artificial-fluid viscous term). @p mass is
       * lumped_mass().
       */
      void
      interaction_force(const Vector<double>      &u,
                        const Vector<double>      &v,
                        const Vector<double>      &a,
                        const Vector<double>      &mass,
                        const std::vector<double> &g,
                        const double               rho_f,
                        const double               mu_f,
                        Vector<double>            &F) const;

      /** External body force integral of rho_s g N_I dX (consistent). */
      void
      gravity_force(const std::vector<double> &g, Vector<double> &f) const;
      /** @} */

      /** @name For solid-only solvers: matrices on the locally owned DoFs */
      /** @{ */

      /**
       * Sets up @p matrix with the sparsity of the solid's DoFs, rows owned as
       * locally_owned_dofs(), respecting @p constraints.
       */
      void
      reinit_matrix(TrilinosWrappers::SparseMatrix  &matrix,
                    const AffineConstraints<double> &constraints) const;

      /**
       * matrix = stiffness_factor dP/du (the tangent of the internal force at @p u) and
       * f = internal_force(u), with the constraints applied to the matrix.
       */
      void
      assemble_tangent(const Vector<double>            &u,
                       const double                     stiffness_factor,
                       const AffineConstraints<double> &constraints,
                       TrilinosWrappers::SparseMatrix  &matrix,
                       Vector<double>                  &f) const;

      /**
       * K = d f_int / du at @p u (the tangent of the internal force: material and geometric
       * parts) and @p f = internal_force(u), both in full on every rank (the ranks' cells
       * summed), K with the pattern of all the solid's cells: for the semi-implicit IFEM
       * coupling. RunAborted as internal_force() when an element inverts.
       */
      void
      tangent_stiffness(const Vector<double> &u, SparseMatrix<double> &K, Vector<double> &f) const;
      /** The mass matrix integral of rho_s N_I N_J, consistent or lumped (diagonal). */
      void
      assemble_mass(const bool                       lumped,
                    const AffineConstraints<double> &constraints,
                    TrilinosWrappers::SparseMatrix  &matrix) const;
      /** @} */

      /**
       * Adds displacement, velocity, the Cauchy stress components, von Mises stress and J
       * to @p data_out; build the patches with deformed_mapping() to see the current
       * configuration. The objects must live until the patches are built.
       */
      void
      attach_output(DataOut<dim> &data_out) const;

      /** A mapping onto the current configuration X + displacement (for output). */
      std::unique_ptr<Mapping<dim>>
      deformed_mapping() const;

    private:
      /**
       * For each locally owned cell (until an element inverts; then RunAborted on every
       * rank): action(dofs, cell tangent, cell internal force).
       */
      template <typename CellAction>
      void
      tangent_cell_loop(const Vector<double> &u, const CellAction &action) const;

      MPI_Comm                             communicator;
      parallel::shared::Triangulation<dim> triangulation;
      FESystem<dim>                        fe;
      MappingQ<dim>                        mapping;
      QGauss<dim>                          quadrature;
      DoFHandler<dim>                      dof_handler;
      IndexSet                             owned_dofs;
      std::unique_ptr<Material<dim>>       material;
      double                               rho_s;

      std::vector<std::array<types::global_dof_index, dim>> node_to_dofs;
      std::vector<Point<dim>>                               reference_nodes;
      std::vector<unsigned int>                             dof_to_node;
      std::vector<unsigned int>                             dof_to_component;

      mutable std::unique_ptr<DataPostprocessor<dim>> stress_postprocessor;
      mutable SparsityPattern                         full_sparsity; ///< tangent_stiffness()
    };
  } // namespace solid
} // namespace ifem
