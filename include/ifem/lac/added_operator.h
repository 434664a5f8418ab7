#pragma once

#include <deal.II/base/types.h>

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace lac
  {
    /**
     * Rows of a sparse matrix whose columns are fluid DoFs, in compressed form: row i holds
     * the (columns[k], values[k]) for k from offsets[i] to offsets[i + 1].
     */
    struct SparseRows
    {
      std::vector<std::size_t>             offsets = {0};
      std::vector<types::global_dof_index> columns;
      std::vector<double>                  values;

      unsigned int
      n_rows() const
      {
        return offsets.size() - 1;
      }
      /** Forgets every row. */
      void
      clear()
      {
        offsets.assign(1, 0);
        columns.clear();
        values.clear();
      }
      /** Appends an entry to the last row (open it with end_row() of the one before). */
      void
      add(const types::global_dof_index column, const double value)
      {
        columns.push_back(column);
        values.push_back(value);
      }
      /** Closes the row being appended to. */
      void
      end_row()
      {
        offsets.push_back(columns.size());
      }
    };



    /**
     * A linear operator L on the fluid's velocity that something outside the fluid adds to
     * the momentum equation of every step: L v in the residual, L in the Jacobian. The
     * semi-implicit IFEM coupling is one (L = Phi^T C Phi, the immersed solid's linearised
     * response, see ImmersedSolidOperator).
     *
     * L is given in factored form, L = P^T C P: P has few rows (the solid's points) and
     * fluid DoFs as columns, C is small and sparse. The solvers assemble L from these and
     * solve with it by the capacitance matrix (CapacitanceSolver).
     *
     * L acts on unconstrained vectors: NavierStokes applies its constraints around it (a
     * hanging node's value is taken from its masters before, and its share is given to
     * them after; Dirichlet DoFs do not take part), as it does for its own cell terms.
     */
    class AddedOperator
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      virtual ~AddedOperator() = default;

      /**
       * dst += L src. Both are fluid vectors without ghost entries; src holds every entry
       * (the constrained ones set from the constraints).
       */
      virtual void
      vmult_add(VectorType &dst, const VectorType &src) const = 0;

      /** The number of rows of P. */
      virtual unsigned int
      n_factor_rows() const = 0;

      /**
       * Collective: every row of P on every rank, its fluid DoFs and weights
       * (unconstrained: see condense_rows()).
       */
      virtual void
      factor_rows(SparseRows &P) const = 0;

      /** C, n_factor_rows() square. */
      virtual const SparseMatrix<double> &
      middle_matrix() const = 0;
    };



    /**
     * Where CapacitanceSolver forms its dense system: in the space of the added operator's
     * factor rows (the solid's points, size dim x nodes) or of the fluid DoFs they reach
     * (the band); automatic: the one with fewer estimated flops.
     */
    enum class CapacitanceSpace
    {
      automatic,
      solid_points,
      fluid_band
    };

    /**
     * Which way AddedOperatorSolver solves a step while J stays the same: the capacitance
     * matrix, GMRES on J + L, or whichever measures cheaper per step (SolvePathChoice).
     */
    enum class SemiImplicitPath
    {
      capacitance,
      gmres,
      by_cost
    };

    /**
     * How NavierStokes solves its linear systems while an AddedOperator is set: GMRES on
     * (J + L) with right preconditioning by a direct factorisation of (J + L_f), L_f the
     * operator as it was at the last factorisation. The factorisation is renewed when J
     * changes, and when a solve needs more than @p refactorisation_iterations iterations or,
     * with 0, when the iterations beyond those of the first solve after the last
     * factorisation have cost as much time as the factorisation did (the rule that
     * minimises the cost per step when the iterations grow steadily with L's change).
     */
    struct AddedOperatorSolve
    {
      /**
       * With a constant fluid matrix J and an operator in factored form: solve each step
       * exactly by the capacitance matrix of L (CapacitanceSolver), by GMRES, or by the
       * one that measures cheaper (SolvePathChoice).
       */
      SemiImplicitPath path = SemiImplicitPath::capacitance;
      /** With SemiImplicitPath::by_cost: the counted steps of a trial. */
      unsigned int     trial_steps                = 4;
      CapacitanceSpace capacitance_space          = CapacitanceSpace::automatic;
      double           relative_tolerance         = 1e-10;
      unsigned int     refactorisation_iterations = 0;
      unsigned int     max_iterations             = 100;
    };
  } // namespace lac
} // namespace ifem
