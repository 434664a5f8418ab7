#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/block_extraction.h>

#include <memory>
#include <vector>

namespace ifem
{
  namespace lac
  {
    using namespace dealii;

    /**
     * Block upper-triangular preconditioner for a saddle-point matrix K = [A B^T; B 0] whose
     * pressure DoFs are an IndexSet of one vector (no block vectors): z_p = S~^{-1} r_p,
     * then z_u = A^{-1} (r_u - B^T z_p), with the Cahouet-Chabard approximation of the Schur
     * complement S = B A^{-1} B^T for A = rho a0/dt M + mu L:
     *
     *   -S~^{-1} = (mu + gamma) M_p^{-1} + (rho a0 / dt) L_p^{-1}
     *
     * (the second term only for transient steps; for the steady equations it is the
     * pressure mass matrix alone). A^{-1}, M_p^{-1} and L_p^{-1} are one AMG cycle each, on
     * the blocks alone in their own numbering (BlockExtraction): L_p the pressure Laplacian
     * with p = 0 where the velocity is not prescribed.
     */
    class BlockTriangularPreconditioner
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * @p velocity_amg: of A; @p mass_amg: of M_p / (mu + gamma); @p laplace_amg: of L_p,
       * nullptr for the steady equations, @p laplace_coefficient its factor rho a0/dt and
       * @p laplace_zero the positions in the pressure block where L_p^{-1} r is 0. All
       * references must outlive this object.
       */
      BlockTriangularPreconditioner(const TrilinosWrappers::SparseMatrix    &system_matrix,
                                    const BlockExtraction                   &blocks,
                                    const TrilinosWrappers::PreconditionAMG &velocity_amg,
                                    const TrilinosWrappers::PreconditionAMG &mass_amg,
                                    const TrilinosWrappers::PreconditionAMG *laplace_amg,
                                    const std::vector<unsigned int>         &laplace_zero,
                                    const double    laplace_coefficient,
                                    const IndexSet &owned_dofs,
                                    const MPI_Comm  comm);

      void
      vmult(VectorType &dst, const VectorType &src) const;

    private:
      const TrilinosWrappers::SparseMatrix    &system_matrix;
      const BlockExtraction                   &blocks;
      const TrilinosWrappers::PreconditionAMG &velocity_amg;
      const TrilinosWrappers::PreconditionAMG &mass_amg;
      const TrilinosWrappers::PreconditionAMG *laplace_amg;
      const std::vector<unsigned int>         &laplace_zero;
      const double                             laplace_coefficient;
      mutable VectorType                       full, full_product;
      mutable VectorType                       r_p, z_p, t_p, r_u, z_u;
    };



    /**
     * FGMRES on a saddle-point system with the BlockTriangularPreconditioner: owns the
     * blocks of its preconditioner and their AMG hierarchies. reinit() once per mesh;
     * initialize() extracts A and M_p and builds their hierarchies anew, and those of L_p
     * once per mesh (L_p does not change with the step); solve() throws
     * SolverControl::NoConvergence when FGMRES does not converge.
     */
    class SaddlePointSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * For a new mesh: the monolithic owned DoFs and the owned pressure DoFs.
       * Releases what belonged to the old one.
       */
      void
      reinit(const IndexSet &owned_dofs,
             const IndexSet &owned_pressure_dofs,
             const MPI_Comm  comm);

      /**
       * @p preconditioner_matrix diag(A, M_p / (mu + gamma)); @p pressure_laplace_matrix
       * diag(M_u, L_p), used when @p laplace_coefficient (rho a0 / dt) is not 0 (a
       * transient step), with @p laplace_constraints (p = 0 where the velocity is not
       * prescribed); @p constant_modes those of the velocity-pressure element.
       */
      void
      initialize(const TrilinosWrappers::SparseMatrix &preconditioner_matrix,
                 const TrilinosWrappers::SparseMatrix &pressure_laplace_matrix,
                 const double                          laplace_coefficient,
                 const AffineConstraints<double>      &laplace_constraints,
                 const std::vector<std::vector<bool>> &constant_modes);

      /**
       * Solves K x = b to @p relative_tolerance ||b|| in at most @p max_iterations; returns
       * the iterations.
       */
      unsigned int
      solve(const TrilinosWrappers::SparseMatrix &K,
            VectorType                           &x,
            const VectorType                     &b,
            const unsigned int                    max_iterations,
            const double                          relative_tolerance) const;

      /** Releases the blocks and the hierarchies (before the matrices change size). */
      void
      clear();

    private:
      std::unique_ptr<BlockExtraction>                   blocks;
      TrilinosWrappers::SparseMatrix                     velocity_matrix;
      TrilinosWrappers::SparseMatrix                     mass_matrix;
      TrilinosWrappers::SparseMatrix                     laplace_matrix;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> velocity_amg;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> mass_amg;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> laplace_amg;
      std::vector<unsigned int>                          laplace_zero;
      double                                             laplace_coefficient = 0;
    };
  } // namespace lac
} // namespace ifem
