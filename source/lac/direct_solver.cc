#include <ifem/lac/direct_solver.h>

namespace ifem
{
  namespace lac
  {
    DirectSolver::DirectSolver(const std::string                 &package,
                               const MumpsFactorisation::Ordering ordering)
      : package(package)
      , ordering(ordering)
    {
    }



    void
    DirectSolver::factorise(const TrilinosWrappers::SparseMatrix &A, const std::string &what)
    {
      clear(); // through Amesos, MUMPS reads the old matrix when its solver is destroyed
      if (calls_mumps())
        {
          if (!mumps)
            mumps = std::make_unique<MumpsFactorisation>();
          mumps->factorise(A, what, ordering);
          return;
        }
      control = std::make_unique<SolverControl>(1, 0);
      amesos  = std::make_unique<TrilinosWrappers::SolverDirect>(
        *control, TrilinosWrappers::SolverDirect::AdditionalData(false, package));
      amesos->initialize(A);
    }



    void
    DirectSolver::factorise(const TrilinosWrappers::SparseMatrix &layout,
                            std::vector<int>                    &&rows_1,
                            std::vector<int>                    &&columns_1,
                            std::vector<double>                 &&values,
                            const bool                            symmetric,
                            const std::string                    &what)
    {
      AssertThrow(calls_mumps(),
                  ExcMessage(
                    "a matrix in coordinate form is factorised by MUMPS only, not by " +
                    package));
      clear();
      if (!mumps)
        mumps = std::make_unique<MumpsFactorisation>();
      mumps->factorise(layout,
                       std::move(rows_1),
                       std::move(columns_1),
                       std::move(values),
                       symmetric,
                       what,
                       ordering);
    }



    void
    DirectSolver::solve(VectorType &x, const VectorType &b)
    {
      Assert(is_factorised(), ExcMessage("solve() before factorise()"));
      if (amesos)
        amesos->solve(x, b);
      else
        mumps->solve(x, b);
    }



    void
    DirectSolver::clear()
    {
      amesos.reset();
      control.reset();
      if (mumps)
        mumps->clear();
    }
  } // namespace lac
} // namespace ifem
