#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/types.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class Epetra_Map;
class Epetra_Import;

namespace ifem
{
  using namespace dealii;

  namespace lac
  {
    /**
     * A sparse LU factorisation of a square Trilinos matrix by MUMPS, called directly
     * (libdmumps), for what Amesos_Mumps does not offer: several right-hand sides in one
     * solve (MUMPS's BLAS-3 solve phase; Amesos loops over them), solves with the
     * transposed matrix, and selected entries of the inverse (MUMPS's ICNTL(30), which
     * prunes the elimination tree to the requested rows and columns: a block of J^{-1} on a
     * few thousand DoFs costs a fraction of as many back-substitutions).
     *
     * A matrix that is symmetric to round-off is factorised as L D L^T (MUMPS's general
     * symmetric mode, with 2 x 2 pivots for the saddle point's indefiniteness): half the
     * factors, and half the memory traffic of a back-substitution.
     *
     * The matrix is handed to MUMPS distributed as its rows are (each rank its own), the
     * right-hand sides and solutions are centralised on rank 0 (the host), where the
     * callers of solve_on_host() and inverse_entries() keep their dense data; solve() takes
     * and returns distributed vectors. Every call is collective over the matrix's
     * communicator. Failures (a singular matrix, memory) throw RunAborted with MUMPS's
     * error code.
     */
    class MumpsFactorisation
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      MumpsFactorisation();
      ~MumpsFactorisation();
      MumpsFactorisation(const MumpsFactorisation &) = delete;
      MumpsFactorisation &
      operator=(const MumpsFactorisation &) = delete;

      /** The fill-reducing ordering of MUMPS's analysis (its ICNTL(7)). */
      enum class Ordering
      {
        /** MUMPS's choice (PORD with Debian's build). */
        automatic,
        /**
         * Approximate minimum degree: on the Taylor-Hood channel of Turek-Hron FSI2 with
         * the flag's added operator (36507 DoFs) 4.6e6 factor entries against PORD's 4.8e6,
         * and a factorisation in 0.47 s against 0.76 s (doc/ifem.md).
         */
        amd
      };

      /**
       * The faster ordering for a finite element matrix in @p dim dimensions, as measured
       * on the Taylor-Hood systems of ifem's scenes (doc/fluid.md, "Linear solvers"):
       * amd in 2D, MUMPS's choice (PORD, a nested dissection) in 3D, where AMD's fill
       * made the factorisations 1.3 times slower.
       */
      static Ordering
      ordering_for(const int dim)
      {
        return dim == 2 ? Ordering::amd : Ordering::automatic;
      }

      /**
       * Analyses and factorises @p A (any earlier factorisation is released), as L D L^T
       * if it is symmetric to round-off (is_symmetric()). @p what names the matrix in
       * error messages.
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &A,
                const std::string                    &what,
                const Ordering                        ordering = Ordering::automatic);

      /**
       * Analyses and factorises the matrix of the size and row distribution of @p layout
       * whose entries are given in coordinate form: 1-based global row and column indices
       * and values, each rank any entries of its own rows, a pair that appears several
       * times standing for the sum of its values (MUMPS's assembled format sums them), so
       * that a sum of matrices needs no merged sparsity pattern. A @p symmetric matrix is
       * given by the entries with column >= row and factorised as L D L^T. The entry
       * vectors are taken over and kept until the factorisation is released. Only
       * @p layout's size, communicator and row distribution are used, not its entries.
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &layout,
                std::vector<int>                    &&rows_1,
                std::vector<int>                    &&columns_1,
                std::vector<double>                 &&values,
                const bool                            symmetric,
                const std::string                    &what,
                const Ordering                        ordering = Ordering::automatic);

      /**
       * Appends the rows this rank owns of @p A to coordinate lists for factorise(): 1-based
       * global row and column indices and values; with @p upper_triangle only the entries
       * with column >= row (a symmetric matrix's input).
       */
      static void
      append_entries(const TrilinosWrappers::SparseMatrix &A,
                     const bool                            upper_triangle,
                     std::vector<int>                     &rows_1,
                     std::vector<int>                     &columns_1,
                     std::vector<double>                  &values);

      /**
       * True if @p A is symmetric to round-off, tested on A x against A^T x for two fixed
       * vectors (2 ||A x - A^T x|| <= 1e-13 ||A x||, each; an unsymmetric matrix would have
       * to be symmetric on both to pass). Collective.
       */
      static bool
      is_symmetric(const TrilinosWrappers::SparseMatrix &A);

      /** Releases the factorisation. */
      void
      clear();

      bool
      is_factorised() const
      {
        return instance != nullptr;
      }

      /** The matrix's size (0 before factorise()). */
      types::global_dof_index
      size() const
      {
        return n;
      }

      /**
       * True if the matrix is symmetric to round-off (tested at factorise(): then it is
       * factorised as L D L^T, and A^{-1} is symmetric as well).
       */
      bool
      is_symmetric() const
      {
        return symmetric;
      }

      /** True on the rank that holds the centralised right-hand sides (rank 0). */
      bool
      is_host() const
      {
        return host;
      }

      /** x = A^{-1} b (or A^{-T} b), distributed owned vectors on A's row distribution. */
      void
      solve(VectorType &x, const VectorType &b, const bool transpose = false);

      /**
       * Solves in place for @p n_rhs right-hand sides stored column by column in @p rhs
       * (size() * n_rhs values on the host; ignored elsewhere), all in one MUMPS solve.
       */
      void
      solve_on_host(std::vector<double> &rhs, const unsigned int n_rhs, const bool transpose);

      /** Gathers a distributed vector onto the host (size() values there, none elsewhere). */
      void
      gather(const VectorType &v, std::vector<double> &host_values) const;

      /** Scatters host values into a distributed vector (the inverse of gather()). */
      void
      scatter(const std::vector<double> &host_values, VectorType &v) const;

      /**
       * Entries (A^{-1})_{i j} for the pairs the host lists: @p columns[k] and the rows
       * @p rows[k] (global indices; each column at most once). @p values[k][r] is the
       * entry of rows[k][r], on the host (the other ranks pass empty lists and get none).
       * (MUMPS computes entries of A^{-1} only: its ICNTL(9), the transposed solve, does
       * not apply here; entries of A^{-T} are those of A^{-1} with rows and columns
       * swapped.)
       */
      void
      inverse_entries(const std::vector<types::global_dof_index>              &columns,
                      const std::vector<std::vector<types::global_dof_index>> &rows,
                      std::vector<std::vector<double>>                        &values);

      /** How inverse_entries() computes the entries. */
      enum class InverseMethod
      {
        /**
         * On one rank selected_entries. On several: a method not used yet takes up to 64
         * of the requests (selected entries first, then unit solves), and the rest go to
         * whichever took less wall time per requested column the last time it was used
         * (measured on the host, the choice broadcast). On the paper's leaflet the pruned
         * solve is 6 times slower than the unit solves on 2 ranks, on OpenIFEM's scene
         * twice as fast (doc/ifem.md).
         */
        by_cost,
        /** MUMPS's pruned solve for the requested entries (ICNTL(30)). */
        selected_entries,
        /** Back-substitutions with unit vectors, 64 columns per solve. */
        unit_solves
      };

      /** The method of the next inverse_entries() calls (by_cost unless set). */
      void
      set_inverse_method(const InverseMethod method)
      {
        inverse_method = method;
      }

      /**
       * The method of the last inverse_entries() call's last part (selected_entries before
       * any; by_cost may split a call between the two).
       */
      InverseMethod
      last_inverse_method() const
      {
        return last_method;
      }

      /**
       * Memory of the factorisation in MB, summed over the ranks (MUMPS's INFOG(22): what
       * the factorisation used at its peak).
       */
      double
      memory_mb() const
      {
        return memory;
      }

      /** Entries of the factors (MUMPS's INFOG(29)). */
      std::int64_t
      factor_entries() const
      {
        return n_factor_entries;
      }

    private:
      /** Runs MUMPS phase @p job; RunAborted on an error (@p phase names it). */
      void
      run(const int job, const char *phase);

      /** inverse_entries() by MUMPS's pruned solve. */
      void
      selected_inverse_entries(const std::vector<types::global_dof_index>              &columns,
                               const std::vector<std::vector<types::global_dof_index>> &rows,
                               std::vector<std::vector<double>> &entries);

      /** inverse_entries() by blocked back-substitutions with unit vectors. */
      void
      unit_solve_inverse_entries(const std::vector<types::global_dof_index> &columns,
                                 const std::vector<std::vector<types::global_dof_index>> &rows,
                                 std::vector<std::vector<double>> &entries);

      InverseMethod inverse_method = InverseMethod::by_cost;
      InverseMethod last_method    = InverseMethod::selected_entries;
      /** Whether each method (selected entries, unit solves) has been used (every rank). */
      bool measured[2] = {false, false};
      /** Wall seconds per requested column of each method's last use (on the host). */
      double seconds_per_column[2] = {0, 0};

      struct Instance;
      std::unique_ptr<Instance>      instance;
      MPI_Comm                       comm      = MPI_COMM_SELF;
      bool                           host      = true;
      bool                           symmetric = false;
      types::global_dof_index        n         = 0;
      std::string                    what;
      std::unique_ptr<Epetra_Map>    host_map;
      std::unique_ptr<Epetra_Map>    row_map;
      std::unique_ptr<Epetra_Import> to_host; ///< from the row map to the host's map
      // the matrix in MUMPS's distributed coordinate format (1-based), kept while it is
      // factorised
      std::vector<int>    rows_1, columns_1;
      std::vector<double> values;
      double              memory           = 0;
      std::int64_t        n_factor_entries = 0;

      /**
       * Sets up the maps and MUMPS's instance for the entries held in rows_1, columns_1
       * and values (symmetric, comm, host, n and what set), analyses and factorises.
       */
      void
      analyse_and_factorise(const Epetra_Map &rows, const Ordering ordering);
    };
  } // namespace lac
} // namespace ifem
