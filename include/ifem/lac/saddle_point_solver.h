#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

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
     * pressure mass matrix alone). A^{-1} and M_p^{-1} are one AMG cycle on the
     * block-diagonal diag(A, M_p / (mu + gamma)), whose blocks do not couple; L_p^{-1} is one
     * AMG cycle on diag(M_u, L_p), L_p the pressure Laplacian with p = 0 where the velocity
     * is not prescribed (@p laplace_constraints).
     */
    class BlockTriangularPreconditioner
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * @p laplace_amg: nullptr for the steady equations; @p laplace_coefficient: rho a0/dt.
       * All references must outlive this object.
       */
      BlockTriangularPreconditioner(const TrilinosWrappers::SparseMatrix    &system_matrix,
                                    const TrilinosWrappers::PreconditionAMG &amg,
                                    const TrilinosWrappers::PreconditionAMG *laplace_amg,
                                    const AffineConstraints<double> &laplace_constraints,
                                    const double                     laplace_coefficient,
                                    const IndexSet                  &owned_pressure_dofs,
                                    const IndexSet                  &owned_dofs,
                                    const MPI_Comm                   comm);

      void
      vmult(VectorType &dst, const VectorType &src) const;

    private:
      const TrilinosWrappers::SparseMatrix    &system_matrix;
      const TrilinosWrappers::PreconditionAMG &amg;
      const TrilinosWrappers::PreconditionAMG *laplace_amg;
      const AffineConstraints<double>         &laplace_constraints;
      const double                             laplace_coefficient;
      const IndexSet                          &owned_pressure_dofs;
      mutable VectorType                       tmp, tmp2, tmp3;
    };



    /**
     * FGMRES on a saddle-point system with the BlockTriangularPreconditioner: owns its AMG
     * hierarchies. initialize() builds the one of diag(A, M_p / (mu + gamma)) anew and that of
     * diag(M_u, L_p) once per mesh (neither L_p nor M_u changes with the step; clear() when the
     * mesh does); solve() throws
     * SolverControl::NoConvergence when FGMRES does not converge.
     */
    class SaddlePointSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * @p preconditioner_matrix diag(A, M_p / (mu + gamma)); @p pressure_laplace_matrix
       * diag(M_u, L_p), used when @p laplace_coefficient (rho a0 / dt) is not 0 (a
       * transient step); @p constant_modes those of the velocity-pressure element for AMG.
       * The matrices must outlive the next solve().
       */
      void
      initialize(const TrilinosWrappers::SparseMatrix &preconditioner_matrix,
                 const TrilinosWrappers::SparseMatrix &pressure_laplace_matrix,
                 const double                          laplace_coefficient,
                 const std::vector<std::vector<bool>> &constant_modes);

      /**
       * Solves K x = b to @p relative_tolerance ||b|| in at most @p max_iterations; returns
       * the iterations. @p laplace_constraints: p = 0 where the velocity is not prescribed.
       */
      unsigned int
      solve(const TrilinosWrappers::SparseMatrix &K,
            VectorType                           &x,
            const VectorType                     &b,
            const AffineConstraints<double>      &laplace_constraints,
            const IndexSet                       &owned_pressure_dofs,
            const unsigned int                    max_iterations,
            const double                          relative_tolerance) const;

      /** Releases both hierarchies (before the matrices change size: a new mesh). */
      void
      clear();

    private:
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> laplace_amg;
      double                                             laplace_coefficient = 0;
    };
  } // namespace lac
} // namespace ifem
