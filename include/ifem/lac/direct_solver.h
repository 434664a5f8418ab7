#pragma once

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/mumps_factorisation.h>

#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace lac
  {
    /**
     * A sparse direct solver of a distributed Trilinos matrix by the package that
     * Fluid/Direct solver package names: with Amesos_Mumps, MUMPS called directly
     * (MumpsFactorisation: L D L^T for a matrix symmetric to round-off, the ordering of
     * the matrix's dimension); with any other Amesos package (Amesos_Klu, Amesos_Lapack),
     * deal.II's TrilinosWrappers::SolverDirect. The fluid's solver, the start-up guard and
     * the semi-implicit coupling's J + L share it, so that the choice is made in one place.
     *
     * Through Amesos the factorised matrix is referred to until the factorisation is
     * released (clear() or the next factorise()): it must outlive it. MUMPS called directly
     * keeps its own copy of the entries.
     */
    class DirectSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * @p package an Amesos package name; @p ordering MUMPS's fill-reducing ordering
       * when the package is Amesos_Mumps.
       */
      DirectSolver(const std::string &package, const MumpsFactorisation::Ordering ordering);

      /** Whether the package is Amesos_Mumps, so that MUMPS is called directly. */
      bool
      calls_mumps() const
      {
        return package == "Amesos_Mumps";
      }

      /**
       * Factorises @p A (any earlier factorisation is released first). @p what names the
       * matrix in MUMPS's error messages.
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &A, const std::string &what);

      /**
       * With calls_mumps() only: factorises the matrix given by its entries in
       * coordinate form (MumpsFactorisation::factorise() of the same arguments).
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &layout,
                std::vector<int>                    &&rows_1,
                std::vector<int>                    &&columns_1,
                std::vector<double>                 &&values,
                const bool                            symmetric,
                const std::string                    &what);

      /** x = A^{-1} b, distributed owned vectors; after a factorise(). */
      void
      solve(VectorType &x, const VectorType &b);

      /** Releases the factorisation. */
      void
      clear();

      bool
      is_factorised() const
      {
        return (mumps && mumps->is_factorised()) || amesos;
      }

    private:
      const std::string                               package;
      const MumpsFactorisation::Ordering              ordering;
      std::unique_ptr<MumpsFactorisation>             mumps;
      std::unique_ptr<SolverControl>                  control; ///< Amesos's (one "step")
      std::unique_ptr<TrilinosWrappers::SolverDirect> amesos;
    };
  } // namespace lac
} // namespace ifem
