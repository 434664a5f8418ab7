#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/added_operator.h>
#include <ifem/lac/capacitance_solver.h>
#include <ifem/lac/direct_solver.h>
#include <ifem/lac/solve_path_choice.h>

#include <array>
#include <functional>
#include <memory>
#include <string>

namespace ifem
{
  namespace lac
  {
    /**
     * Solves (J + L) x = b for a sparse matrix J (the fluid's Jacobian) and an AddedOperator
     * L (the semi-implicit coupling's solid term), by one of two paths:
     *   - while J stays the same from step to step and L has a factored form: exactly, by
     *     the capacitance matrix of L with a factorisation of J alone (CapacitanceSolver);
     *     or, as AddedOperatorSolve::path says, by the path below, or by whichever of the
     *     two measures cheaper per step (SolvePathChoice);
     *   - otherwise: GMRES on J + L, right-preconditioned by a direct factorisation of
     *     J + L_f, L_f the operator at the last factorisation. The factorisation is renewed
     *     when J changes and by the rule of AddedOperatorSolve (a fixed number of
     *     iterations, or the automatic one that balances the cost of the extra iterations
     *     against that of a factorisation).
     *
     * L acts on unconstrained vectors: the solver applies the homogeneous constraints of
     * the system around it (a hanging node's value is taken from its masters before, its
     * share is given to them after, Dirichlet DoFs drop out), as the cell terms of J are.
     */
    class AddedOperatorSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /** What the solves have cost since the solver was made. */
      struct Statistics
      {
        unsigned int solves         = 0;
        unsigned int iterations     = 0; ///< GMRES iterations, all solves
        unsigned int max_iterations = 0; ///< of one solve
        unsigned int factorisations = 0;
        /** The last factorisation's matrix: with the package Amesos_Mumps (MUMPS called
         * directly) the non-zeros of J and in added_entries the entries of L given to
         * MUMPS to sum into it (in one triangle if J + L is symmetric, pairs repeated);
         * with another package the non-zeros of the merged J + L. */
        std::size_t nonzeros      = 0;
        std::size_t added_entries = 0;
        /** Factorisations of J + L with C's symmetric part (J symmetric, C not). */
        unsigned int symmetrised = 0;
        /** Solves in which GMRES did not converge with a fresh factorisation of C's
         * symmetric part, repeated with the true (unsymmetric) J + L factorised; from the
         * first of them on, every factorisation is of the true J + L. */
        unsigned int unsymmetric_retries     = 0;
        unsigned int capacitance_solves      = 0; ///< exact solves with J's factorisation
        unsigned int capacitance_columns     = 0; ///< columns of J^{-1} they computed
        unsigned int capacitance_band_solves = 0; ///< of them, in the fluid band's space
        unsigned int capacitance_size        = 0; ///< of the last one's dense matrix
        /** The dense capacitance systems (either space): LU factorisations, solves by
         * GMRES preconditioned with an earlier one, and their iterations. */
        std::size_t  capacitance_lu                   = 0;
        std::size_t  capacitance_reference_solves     = 0;
        std::size_t  capacitance_reference_iterations = 0;
        unsigned int capacitance_band        = 0; ///< band DoFs held after the last solve
        unsigned int capacitance_compactions = 0; ///< band cut down to the reached DoFs
        /** The capacitance solver's memory (J's factorisation, J^{-1} on the band and the
         * dense work matrices), MB: after the last solve, and the largest. */
        double capacitance_memory      = 0;
        double capacitance_peak_memory = 0;
        /** With SemiImplicitPath::by_cost: the steps each path solved (capacitance,
         * GMRES), their last measured costs in seconds per step (negative: not yet), and
         * the changes of path. */
        std::array<unsigned int, 2> by_cost_steps    = {{0, 0}};
        std::array<double, 2>       by_cost_costs    = {{-1., -1.}};
        unsigned int                by_cost_switches = 0;
      };

      /** Adds the entries of J's sparsity pattern (constraints condensed) to its argument. */
      using SparsityFunction = std::function<void(TrilinosWrappers::SparsityPattern &)>;

      /**
       * @p constraints: the homogeneous constraints of the system; @p owned and
       * @p relevant: the DoFs of this rank and those it sees; @p package: the Amesos direct
       * solver; @p make_sparsity: J's pattern. The references must outlive this object;
       * call reinit() after the DoFs change.
       */
      AddedOperatorSolver(const AffineConstraints<double> &constraints,
                          const IndexSet                  &owned,
                          const IndexSet                  &relevant,
                          const MPI_Comm                   comm,
                          const std::string               &package,
                          const SparsityFunction          &make_sparsity,
                          TimerOutput                     &timer);
      ~AddedOperatorSolver();

      /** The operator (which must outlive its use here) and how to solve with it. */
      void
      set_operator(const AddedOperator &op, const AddedOperatorSolve &settings);

      /** The DoFs have changed: work vectors anew, every factorisation forgotten. */
      void
      reinit();

      /** J has changed: J + L is factorised again before the next solve, J's columns go. */
      void
      matrix_changed();

      /**
       * Solves (J + L) @p x = @p b (owned vectors). @p J_unchanged: J is the one of the
       * previous solve (the capacitance path may be taken). @p iterate: the iterate the
       * step started from, which sets the scale of GMRES's tolerance. @p time names the step
       * in the error of a GMRES that does not converge even with a fresh factorisation
       * (RunAborted).
       */
      void
      solve(const TrilinosWrappers::SparseMatrix &J,
            const bool                            J_unchanged,
            VectorType                           &x,
            const VectorType                     &b,
            const VectorType                     &iterate,
            const double                          time);

      /**
       * @p dst += @p factor times L @p x, condensed; @p x satisfies the constraints (it is
       * taken as it is). For the residual: -R gains -L x.
       */
      void
      add_operator(const VectorType &x, const double factor, VectorType &dst) const;

      /** GMRES iterations of the last solve (0 for the capacitance path). */
      unsigned int
      last_iterations() const
      {
        return last_linear_iterations;
      }

      const Statistics &
      statistics() const
      {
        return statistics_;
      }

    private:
      /** dst += condensed L src (the constraints are applied to src first). */
      void
      apply_operator(VectorType &dst, const VectorType &src) const;
      /** Assembles J + L and factorises it (with C's symmetric part if J is symmetric, C
       * is not, MUMPS is called directly and no symmetrised factorisation has failed). */
      void
      factorise(const TrilinosWrappers::SparseMatrix &J);
      /** The capacitance path: exactly, with J's factorisation (J stays the same). */
      void
      solve_by_capacitance(VectorType                           &x,
                           const VectorType                     &b,
                           const TrilinosWrappers::SparseMatrix &J);
      /** GMRES on (J + L) x = b, preconditioned by the last factorisation. */
      void
      solve_by_gmres(const TrilinosWrappers::SparseMatrix &J,
                     VectorType                           &x,
                     const VectorType                     &b,
                     const VectorType                     &iterate,
                     const double                          time);

      const AffineConstraints<double> &constraints;
      const IndexSet                  &owned;
      const IndexSet                  &relevant;
      const MPI_Comm                   comm;
      const SparsityFunction           make_sparsity;
      TimerOutput                     &timer;

      const AddedOperator *op = nullptr;
      AddedOperatorSolve   settings;
      Statistics           statistics_;
      unsigned int         last_linear_iterations = 0;

      /** J + L_f, assembled for an Amesos package other than Amesos_Mumps. */
      TrilinosWrappers::SparseMatrix     coupled_matrix;
      DirectSolver                       coupled_solver;             ///< J + L's factorisation
      bool                               factorisation_stale = true; ///< renew first
      std::unique_ptr<CapacitanceSolver> capacitance;                ///< for a constant J
      std::unique_ptr<SolvePathChoice>   path_choice; ///< with SemiImplicitPath::by_cost
      double                             factorisation_time = 0; ///< wall time of the last one
      double       extra_iteration_time                     = 0; ///< spent on iterations since
      unsigned int iterations_after_factorisation = 0;     ///< of the first solve after it
      double       iteration_time_estimate        = 0;     ///< of one GMRES iteration
      bool         last_stale_solve_failed        = false; ///< the next one factorises first
      bool         factorised_symmetrised         = false; ///< the last factorisation took C's
                                                           ///< symmetric part
      bool symmetrised_failed = false;                     ///< once: factorise J + L as it is
      /** Owned work vectors. */
      mutable std::array<VectorType, 4> work;
    };
  } // namespace lac
} // namespace ifem
