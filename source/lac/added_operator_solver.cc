#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/solver_gmres.h>

#include <ifem/base/input_error.h>
#include <ifem/lac/added_operator_solver.h>
#include <ifem/lac/condensation.h>
#include <ifem/lac/function_operator.h>

#include <algorithm>
#include <unordered_map>

namespace ifem
{
  namespace lac
  {
    namespace
    {
      /** True if the square matrix @p C equals its transpose to 1e-13 of its largest entry. */
      bool
      is_symmetric(const SparseMatrix<double> &C)
      {
        const double tolerance = 1e-13 * C.linfty_norm();
        for (unsigned int i = 0; i < C.m(); ++i)
          for (auto it = C.begin(i); it != C.end(i); ++it)
            if (std::abs(it->value() - C.el(it->column(), i)) > tolerance)
              return false;
        return true;
      }
    } // namespace


    AddedOperatorSolver::AddedOperatorSolver(const AffineConstraints<double> &constraints,
                                             const IndexSet                  &owned,
                                             const IndexSet                  &relevant,
                                             const MPI_Comm                   comm,
                                             const std::string               &package,
                                             const SparsityFunction          &make_sparsity,
                                             TimerOutput                     &timer)
      : constraints(constraints)
      , owned(owned)
      , relevant(relevant)
      , comm(comm)
      , make_sparsity(make_sparsity)
      , timer(timer)
      , coupled_solver(package, MumpsFactorisation::Ordering::amd)
    {
      reinit();
    }



    AddedOperatorSolver::~AddedOperatorSolver() = default;



    void
    AddedOperatorSolver::set_operator(const AddedOperator &added, const AddedOperatorSolve &s)
    {
      op                  = &added;
      settings            = s;
      factorisation_stale = true;
      if (settings.path != SemiImplicitPath::gmres && op->n_factor_rows() > 0)
        {
          if (!capacitance)
            capacitance = std::make_unique<CapacitanceSolver>(constraints, timer);
        }
      else
        capacitance.reset();
      if (settings.path == SemiImplicitPath::by_cost && capacitance)
        {
          if (!path_choice)
            path_choice = std::make_unique<SolvePathChoice>(settings.trial_steps);
        }
      else
        path_choice.reset();
    }



    void
    AddedOperatorSolver::reinit()
    {
      for (auto &w : work)
        w.reinit(owned, comm);
      factorisation_stale = true;
      coupled_solver.clear(); // the factorisation of the old DoFs' J + L goes
      coupled_matrix.clear();
      if (capacitance)
        capacitance->clear();
    }



    void
    AddedOperatorSolver::matrix_changed()
    {
      factorisation_stale = true;
      if (capacitance)
        capacitance->clear();
    }



    void
    AddedOperatorSolver::solve(const TrilinosWrappers::SparseMatrix &J,
                               const bool                            J_unchanged,
                               VectorType                           &x,
                               const VectorType                     &b,
                               const VectorType                     &iterate,
                               const double                          time)
    {
      Assert(op != nullptr, ExcMessage("AddedOperatorSolver: no operator set"));
      // The exact capacitance solve pays off once J stays the same from step to step
      // (the steps with a new J, e.g. the first two of BDF2, use GMRES on J + L)
      const bool may_use_capacitance = capacitance && J_unchanged && op->n_factor_rows() > 0;
      if (may_use_capacitance && path_choice)
        {
          // by cost: the path the choice names, timed (the largest time over the ranks,
          // so that all make the same choice)
          const SolvePathChoice::Path path = path_choice->path();
          Timer                       clock;
          if (path == SolvePathChoice::capacitance)
            solve_by_capacitance(x, b, J);
          else
            solve_by_gmres(J, x, b, iterate, time);
          path_choice->record(Utilities::MPI::max(clock.wall_time(), comm));
          for (const auto p : {SolvePathChoice::capacitance, SolvePathChoice::gmres})
            {
              statistics_.by_cost_steps[p] = path_choice->steps(p);
              statistics_.by_cost_costs[p] = path_choice->cost(p);
            }
          statistics_.by_cost_switches = path_choice->switches();
        }
      else if (may_use_capacitance)
        solve_by_capacitance(x, b, J);
      else
        solve_by_gmres(J, x, b, iterate, time);
    }



    void
    AddedOperatorSolver::solve_by_capacitance(VectorType                           &x,
                                              const VectorType                     &b,
                                              const TrilinosWrappers::SparseMatrix &J)
    {
      if (!capacitance->is_factorised())
        capacitance->factorise(J);
      const std::size_t n_columns = capacitance->n_columns();
      capacitance->solve(*op, x, b, settings.capacitance_space);
      ++statistics_.capacitance_solves;
      if (capacitance->last_solve_space() == CapacitanceSpace::fluid_band)
        ++statistics_.capacitance_band_solves;
      statistics_.capacitance_size = capacitance->last_system_size();
      statistics_.capacitance_columns += capacitance->n_columns() - n_columns;
      const auto counts                            = capacitance->dense_system_counts();
      statistics_.capacitance_lu                   = counts[0];
      statistics_.capacitance_reference_solves     = counts[1];
      statistics_.capacitance_reference_iterations = counts[2];
      statistics_.capacitance_band                 = capacitance->band_size();
      statistics_.capacitance_compactions          = capacitance->n_band_compactions();
      statistics_.capacitance_memory               = capacitance->memory_mb();
      statistics_.capacitance_peak_memory =
        std::max(statistics_.capacitance_peak_memory, statistics_.capacitance_memory);
      last_linear_iterations = 0;
    }



    void
    AddedOperatorSolver::add_operator(const VectorType &x,
                                      const double      factor,
                                      VectorType       &dst) const
    {
      VectorType &xx = work[0];
      VectorType &y  = work[1];
      xx             = x;
      y              = 0;
      op->vmult_add(y, xx);
      add_condensed(constraints, owned, y, factor, dst);
    }



    void
    AddedOperatorSolver::apply_operator(VectorType &dst, const VectorType &src) const
    {
      VectorType &x = work[0];
      VectorType &y = work[1];
      x             = src;
      constraints.distribute(x); // hanging nodes from their masters, Dirichlet 0
      y = 0;
      op->vmult_add(y, x);
      add_condensed(constraints, owned, y, 1, dst);
      dst.compress(VectorOperation::add);
    }



    void
    AddedOperatorSolver::factorise(const TrilinosWrappers::SparseMatrix &J)
    {
      TimerOutput::Scope scope(timer, "fluid: factorise J + L (direct)");
      Timer              clock;
      coupled_solver.clear(); // through Amesos it refers to coupled_matrix, rebuilt below
      // L = P^T C P with P condensed (on every rank), row by row of P: row i of P times
      // row i of C P; each rank adds the rows of L that it owns
      SparseRows P;
      op->factor_rows(P);
      P = condense_rows(P, constraints, owned, comm);
      // The factorisation is GMRES's preconditioner, and GMRES iterates on the true J + L.
      // With MUMPS, a symmetric J (IMEX or Stokes) and an unsymmetric C (the tangent of a law
      // without a strain energy, as Hooke's co-rotational stress away from the reference
      // state) the preconditioner takes C's symmetric part, so that it is factorised as
      // L D L^T: half the factors and their flops, for an iteration or two more. The
      // solution is the same to GMRES's tolerance. (C's test on each rank's copy, the answer
      // the same on all: MUMPS's mode is.) When C's skew part is large, that preconditioner
      // may fail: solve_by_gmres() then factorises the true J + L, here and from then on.
      const bool J_symmetric =
        coupled_solver.calls_mumps() && MumpsFactorisation::is_symmetric(J);
      const bool C_symmetric =
        J_symmetric && Utilities::MPI::min(int(is_symmetric(op->middle_matrix())), comm) == 1;
      const bool symmetrise  = J_symmetric && !C_symmetric && !symmetrised_failed;
      factorised_symmetrised = symmetrise;
      SparseMatrix<double> C_symmetric_part;
      if (symmetrise)
        {
          const SparseMatrix<double> &C_op = op->middle_matrix();
          C_symmetric_part.reinit(C_op.get_sparsity_pattern());
          for (unsigned int i = 0; i < C_op.m(); ++i)
            for (auto it = C_op.begin(i); it != C_op.end(i); ++it)
              C_symmetric_part.set(i,
                                   it->column(),
                                   0.5 * (it->value() + C_op.el(it->column(), i)));
          ++statistics_.symmetrised;
        }
      const SparseMatrix<double> &C = symmetrise ? C_symmetric_part : op->middle_matrix();
      std::vector<types::global_dof_index>                      row_dofs, columns;
      std::vector<double>                                       row_weights, CP;
      std::unordered_map<types::global_dof_index, unsigned int> slot;
      std::vector<double>                                       values;
      const auto for_each_owned_row = [&](const auto &add_row) {
        for (unsigned int i = 0; i < P.n_rows(); ++i)
          {
            row_dofs.clear();
            row_weights.clear();
            for (std::size_t k = P.offsets[i]; k < P.offsets[i + 1]; ++k)
              if (owned.is_element(P.columns[k]))
                {
                  row_dofs.push_back(P.columns[k]);
                  row_weights.push_back(P.values[k]);
                }
            if (row_dofs.empty())
              continue;
            // (C P)(i, :) on the DoFs of the points C couples i to
            slot.clear();
            columns.clear();
            CP.clear();
            for (auto it = C.begin(i); it != C.end(i); ++it)
              for (std::size_t k = P.offsets[it->column()]; k < P.offsets[it->column() + 1];
                   ++k)
                {
                  const auto [s, is_new] = slot.emplace(P.columns[k], columns.size());
                  if (is_new)
                    {
                      columns.push_back(P.columns[k]);
                      CP.push_back(0.);
                    }
                  CP[s->second] += it->value() * P.values[k];
                }
            for (unsigned int a = 0; a < row_dofs.size(); ++a)
              add_row(row_dofs[a], row_weights[a]);
          }
      };
      if (coupled_solver.calls_mumps())
        {
          // MUMPS called directly, on J's entries and L's rows in coordinate form (MUMPS
          // sums repeated pairs): no merged sparsity pattern and no matrix J + L to build,
          // which took 0.45-0.69 s of the 1.3-1.4 s per factorisation on Turek-Hron FSI2
          // through Amesos. A symmetric J and C (or C's symmetric part, above) give a
          // symmetric J + L: L D L^T on one triangle, with the AMD ordering (Ordering::amd).
          const bool          symmetric = J_symmetric && (C_symmetric || symmetrise);
          std::vector<int>    rows_1, columns_1;
          std::vector<double> entries;
          MumpsFactorisation::append_entries(J, symmetric, rows_1, columns_1, entries);
          const std::size_t n_J = entries.size();
          for_each_owned_row([&](const types::global_dof_index row, const double weight) {
            for (unsigned int b = 0; b < CP.size(); ++b)
              if (!symmetric || columns[b] >= row)
                {
                  rows_1.push_back(row + 1);
                  columns_1.push_back(columns[b] + 1);
                  entries.push_back(weight * CP[b]);
                }
          });
          statistics_.nonzeros      = J.n_nonzero_elements();
          statistics_.added_entries = Utilities::MPI::sum(entries.size() - n_J, comm);
          coupled_solver.factorise(
            J, std::move(rows_1), std::move(columns_1), std::move(entries), symmetric, "J + L");
        }
      else
        {
          // another Amesos package: the matrix J + L assembled
          TrilinosWrappers::SparsityPattern sparsity(owned, owned, relevant, comm);
          make_sparsity(sparsity);
          for_each_owned_row([&](const types::global_dof_index row, const double) {
            sparsity.add_entries(row, columns.begin(), columns.end());
          });
          sparsity.compress();
          coupled_matrix.reinit(sparsity);
          coupled_matrix.add(1.0, J);
          for_each_owned_row([&](const types::global_dof_index row, const double weight) {
            values.resize(CP.size());
            for (unsigned int b = 0; b < CP.size(); ++b)
              values[b] = weight * CP[b];
            coupled_matrix.add(row, columns.size(), columns.data(), values.data(), false);
          });
          coupled_matrix.compress(VectorOperation::add);

          coupled_solver.factorise(coupled_matrix, "J + L");
          statistics_.nonzeros = coupled_matrix.n_nonzero_elements();
        }
      factorisation_stale = false;
      // (the largest over the ranks: every rank must take the same decisions from it)
      factorisation_time   = Utilities::MPI::max(clock.wall_time(), comm);
      extra_iteration_time = 0;
      ++statistics_.factorisations;
    }



    void
    AddedOperatorSolver::solve_by_gmres(const TrilinosWrappers::SparseMatrix &J,
                                        VectorType                           &update,
                                        const VectorType                     &rhs,
                                        const VectorType                     &iterate,
                                        const double                          time)
    {
      bool fresh = false; // the factorisation is of this very system
      // after a solve whose old factorisation failed, this one does not try it either
      const bool after_failure = last_stale_solve_failed;
      last_stale_solve_failed  = false;
      if (factorisation_stale || !coupled_solver.is_factorised() || after_failure)
        {
          factorise(J);
          fresh = true;
        }

      const auto op_function = [&](VectorType &dst, const VectorType &src) {
        J.vmult(dst, src);
        apply_operator(dst, src);
      };
      const auto preconditioner = [&](VectorType &dst, const VectorType &src) {
        coupled_solver.solve(dst, src);
      };
      // The tolerance is relative to the size of the equations, ||(J + L) x|| at the step's
      // start iterate, not to the right-hand side, which tends to zero as the flow settles
      // (the extrapolated start is then almost the solution)
      VectorType &x   = work[2];
      VectorType &lhs = work[3];
      x               = iterate;
      op_function(lhs, x);
      const double tolerance =
        settings.relative_tolerance * std::max(lhs.l2_norm(), rhs.l2_norm());

      const bool automatic = settings.refactorisation_iterations == 0;
      Timer      solve_clock;
      while (true)
        {
          // With the automatic rule, a solve with an old factorisation stops when its
          // iterations would cost more than three new factorisations (and is then
          // repeated with a new one)
          unsigned int limit = settings.max_iterations;
          if (automatic && !fresh && iteration_time_estimate > 0)
            limit = std::min<unsigned int>(limit,
                                           iterations_after_factorisation + 1 +
                                             3 * factorisation_time / iteration_time_estimate);
          SolverControl           control(limit, tolerance);
          SolverGMRES<VectorType> gmres(control,
                                        SolverGMRES<VectorType>::AdditionalData(limit + 2,
                                                                                true));
          update = 0;
          try
            {
              solve_clock.restart();
              TimerOutput::Scope scope(timer, "fluid: GMRES on J + L");
              gmres.solve(make_function_operator<VectorType>(op_function),
                          update,
                          rhs,
                          make_function_operator<VectorType>(preconditioner));
              last_linear_iterations = control.last_step();
              break;
            }
          catch (const SolverControl::NoConvergence &e)
            {
              if (fresh && factorised_symmetrised)
                {
                  // C's symmetric part does not precondition the true J + L well enough
                  // (C's skew part has grown): factorise J + L as it is, now and from now on
                  symmetrised_failed = true;
                  ++statistics_.unsymmetric_retries;
                  factorise(J);
                  continue;
                }
              if (fresh)
                throw RunAborted(
                  "fluid: GMRES on the system with the added operator (the semi-implicit "
                  "coupling) did not converge in " +
                  std::to_string(e.last_step) +
                  " iterations with a fresh factorisation "
                  "(residual " +
                  std::to_string(e.last_residual) + ") at t = " + std::to_string(time));
              // the factorisation is too old: renew it and try once more
              factorise(J);
              fresh                   = true;
              last_stale_solve_failed = true;
              continue;
            }
        }
      ++statistics_.solves;
      statistics_.iterations += last_linear_iterations;
      statistics_.max_iterations = std::max(statistics_.max_iterations, last_linear_iterations);
      // When to factorise again: after a fixed number of iterations, or (automatic) when
      // the iterations the solves took beyond those of the first solve after the
      // factorisation have cost as much as the factorisation did
      // (times the largest over the ranks, so that every rank sets the same iteration
      // limits and renews the factorisation at the same step: GMRES and MUMPS are
      // collective)
      if (last_linear_iterations > 0)
        iteration_time_estimate =
          Utilities::MPI::max(solve_clock.wall_time(), comm) / last_linear_iterations;
      if (fresh)
        iterations_after_factorisation = last_linear_iterations;
      else
        extra_iteration_time +=
          iteration_time_estimate *
          (double(last_linear_iterations) - double(iterations_after_factorisation));
      if (automatic ? extra_iteration_time > factorisation_time :
                      last_linear_iterations > settings.refactorisation_iterations)
        factorisation_stale = true;
    }
  } // namespace lac
} // namespace ifem
