#pragma once

#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/fluid/added_operator.h>

#include <unordered_map>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    /**
     * Solves (J + L) x = r exactly for an added operator in factored form L = P^T C P (P
     * with few rows: the solid's points; C small), with a factorisation of J alone, by the
     * capacitance matrix of L (Woodbury's identity):
     *
     *   z = J^{-1} r,  (I + S C) y = P z with S = P J^{-1} P^T,  x = z - J^{-1} P^T C y.
     *
     * S changes with P (the solid moves), but it needs J^{-1} only on the fluid DoFs that
     * P touches, the band B: the columns J^{-1} e_b, b in B, are computed once (one
     * back-substitution each; new ones as the band grows) and kept while J stays the same.
     * A step then costs two back-substitutions, the products S = P_B H P_B^T and S C, and
     * the LU factorisation of the dense I + S C (size: rows of P). Nothing is iterated, so
     * the cost does not grow with the solid's stiffness or motion, unlike a factorisation
     * of J + L reused as a preconditioner.
     *
     * P's columns are condensed with the fluid's homogeneous constraints (a hanging node's
     * weight goes to its masters, Dirichlet DoFs drop out), so that x is the solution of
     * the condensed system. One MPI rank (the columns are full vectors).
     */
    class CapacitanceSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /** @p constraints: the fluid's homogeneous constraints; the objects must outlive this. */
      CapacitanceSolver(const AffineConstraints<double> &constraints, TimerOutput &timer);

      /** Forgets the columns of J^{-1} (J has changed). */
      void
      clear();

      /**
       * Solves (J + L) x = r, @p J_solver holding the factorisation of J. @p x and @p r
       * are owned fluid vectors.
       */
      void
      solve(TrilinosWrappers::SolverDirect &J_solver,
            const AddedOperator            &L,
            VectorType                     &x,
            const VectorType               &r);

      /** The number of columns of J^{-1} computed since the last clear(). */
      unsigned int
      n_columns() const
      {
        return columns.size();
      }

    private:
      const AffineConstraints<double> &constraints;
      TimerOutput                     &timer;

      std::unordered_map<types::global_dof_index, unsigned int> column_of_dof;
      std::vector<types::global_dof_index>                      column_dofs;
      std::vector<Vector<double>>                               columns; ///< J^{-1} e_b
      /** H(c', c) = (J^{-1})_{dof c, dof c'} on the columns' DoFs (row c' = column c'). */
      FullMatrix<double> H;

      std::vector<std::vector<std::pair<unsigned int, double>>> rows; ///< P, by column
    };
  } // namespace fluid
} // namespace ifem
