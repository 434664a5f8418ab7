#pragma once

#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/lac/added_operator.h>

#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace ifem
{
  namespace lac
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
     * A step then costs two back-substitutions, the products S = P_B G P_B^T and S C
     * (G = J^{-1} on the band), and the LU factorisation of the dense I + S C (size: rows
     * of P); new columns are computed together, as one multi-vector back-substitution.
     * Nothing is iterated, so the cost does not grow with the solid's stiffness or motion,
     * unlike a factorisation of J + L reused as a preconditioner.
     *
     * The same identity can be written in the space of the band instead, with L = E W E^T
     * (E the band's unit columns, W = P_B^T C P_B):
     *
     *   (I + W G) u = W z_B,  x = z - J^{-1} E u,
     *
     * a dense system of size |B|, which depends on the region the solid covers but not on
     * its refinement or degree. Both forms use only the columns the points reach in this
     * solve (the band computed so far also holds those of where the solid has been). solve()
     * takes the smaller of the two by an estimate of their flops (CapacitanceSpace::automatic),
     * or the one it is told.
     *
     * P's columns are condensed with the fluid's homogeneous constraints (a hanging node's
     * weight goes to its masters, Dirichlet DoFs drop out), so that x is the solution of
     * the condensed system. One MPI rank (the columns are full vectors).
     */
    class CapacitanceSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * @p constraints: the fluid's homogeneous constraints; @p package the Amesos direct
       * solver. The objects must outlive this one.
       */
      CapacitanceSolver(const AffineConstraints<double> &constraints,
                        const std::string               &package,
                        TimerOutput                     &timer);
      ~CapacitanceSolver();

      /**
       * Factorises @p J (which must outlive the factorisation); forgets the columns.
       * Failures of the direct solver or a singular capacitance matrix stop the run
       * (RunAborted).
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &J);

      /** True after factorise(), false after clear(). */
      bool
      is_factorised() const
      {
        return solver != nullptr;
      }

      /** Forgets the factorisation and the columns of J^{-1} (J has changed). */
      void
      clear();

      /**
       * Solves (J + L) x = r. @p x and @p r are owned fluid vectors. @p space: where the
       * dense capacitance system is formed.
       */
      void
      solve(const AddedOperator   &L,
            VectorType            &x,
            const VectorType      &r,
            const CapacitanceSpace space = CapacitanceSpace::automatic);

      /** The space the last solve() formed its capacitance system in. */
      CapacitanceSpace
      last_solve_space() const
      {
        return last_space;
      }

      /** The size of the last solve()'s dense capacitance matrix. */
      unsigned int
      last_system_size() const
      {
        return last_size;
      }

      /** The number of columns of J^{-1} computed since the last clear(). */
      unsigned int
      n_columns() const
      {
        return columns.size();
      }

    private:
      /** b += P^T C y with (I + S C) y = P z (S = P G P^T; C the middle matrix). */
      void
      solve_in_point_space(const SparseMatrix<double> &C, const VectorType &z, VectorType &b);

      /** b = E u with (I + W G) u = W z_B (W = P^T C P on the band). */
      void
      solve_in_band_space(const SparseMatrix<double> &C, const VectorType &z, VectorType &b);

      /** LU of the capacitance matrix; RunAborted if it is singular. */
      void
      factorise_capacitance(const char *space);

      /** x = J^{-1} b (@p x and @p b: multi-vectors on J's row map). */
      void
      back_substitute(Epetra_MultiVector &x, const Epetra_MultiVector &b);

      std::string                           package;
      std::unique_ptr<Epetra_LinearProblem> problem;
      std::unique_ptr<Amesos_BaseSolver>    solver;
      std::unique_ptr<Epetra_Map>           map;
      const AffineConstraints<double>      &constraints;
      TimerOutput                          &timer;

      std::unordered_map<types::global_dof_index, unsigned int> column_of_dof;
      std::vector<types::global_dof_index>                      column_dofs;
      std::vector<Vector<double>>                               columns; ///< J^{-1} e_b
      /** G(a, c) = (J^{-1})_{dof a, dof c} on the columns' DoFs (column-major storage). */
      LAPACKFullMatrix<double> G;
      /** G on the columns the points reach in this solve, and their DoFs. */
      LAPACKFullMatrix<double>             G_active;
      std::vector<types::global_dof_index> active_dofs;

      CapacitanceSpace last_space = CapacitanceSpace::solid_points;
      unsigned int     last_size  = 0;
      // work matrices, kept between steps: P G^T and S (point space), W (band space), the
      // capacitance matrix and its LU factors
      FullMatrix<double>       TT, S;
      LAPACKFullMatrix<double> W, capacitance;

      /** P, by active column. */
      std::vector<std::vector<std::pair<unsigned int, double>>> rows;
    };
  } // namespace lac
} // namespace ifem
