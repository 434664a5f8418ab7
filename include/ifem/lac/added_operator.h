#pragma once

#include <deal.II/base/types.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace lac
  {
    /**
     * A linear operator L on the fluid's velocity that something outside the fluid adds to
     * the momentum equation of every step: L v in the residual, L in the Jacobian. The
     * semi-implicit IFEM coupling is one (L = Phi^T C Phi, the immersed solid's linearised
     * response, see ImmersedSolidOperator).
     *
     * L acts on unconstrained vectors: NavierStokes applies its constraints around it (a
     * hanging node's value is taken from its masters before, and its share is given to
     * them after; Dirichlet DoFs do not take part), as it does for its own cell terms.
     */
    class AddedOperator
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /** What for_each_block() hands over: rows, columns and the dense block of L. */
      using BlockFunction = std::function<void(const std::vector<types::global_dof_index> &,
                                               const std::vector<types::global_dof_index> &,
                                               const FullMatrix<double> &)>;

      virtual ~AddedOperator() = default;

      /**
       * dst += L src. Both are fluid vectors without ghost entries; src holds every entry
       * (the constrained ones set from the constraints).
       */
      virtual void
      vmult_add(VectorType &dst, const VectorType &src) const = 0;

      /**
       * L as a sum of dense blocks: calls @p block(rows, columns, values) so that the sum of
       * all blocks over the calls and the ranks is L (for assembling L into a matrix).
       */
      virtual void
      for_each_block(const BlockFunction &block) const = 0;

      /** @name L in factored form, L = P^T C P, P with few rows, C small and sparse */
      /** @{ */
      /** The number of rows of P (0: no factored form). */
      virtual unsigned int
      n_factor_rows() const
      {
        return 0;
      }
      /** Row @p i of P: its fluid DoFs and weights (unconstrained); asked for in the order
       * i = 0, 1, ... */
      virtual void
      factor_row(const unsigned int                    i,
                 std::vector<types::global_dof_index> &dofs,
                 std::vector<double>                  &weights) const
      {
        (void)i;
        dofs.clear();
        weights.clear();
      }
      /** C, n_factor_rows() square (nullptr: no factored form). */
      virtual const SparseMatrix<double> *
      middle_matrix() const
      {
        return nullptr;
      }
      /** @} */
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
       * With a constant fluid matrix J and an operator in factored form, solve each step
       * exactly by the capacitance matrix of L (CapacitanceSolver) instead of GMRES.
       */
      bool             capacitance                = true;
      CapacitanceSpace capacitance_space          = CapacitanceSpace::automatic;
      double           relative_tolerance         = 1e-10;
      unsigned int     refactorisation_iterations = 0;
      unsigned int     max_iterations             = 100;
    };
  } // namespace lac
} // namespace ifem
