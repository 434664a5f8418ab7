#pragma once

#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/lac/added_operator.h>
#include <ifem/lac/mumps_factorisation.h>


#include <array>
#include <functional>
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
     * P touches, the band B: G = J^{-1} restricted to B x B is kept while J stays the same,
     * and when the band grows by new DoFs N only the new entries G(B, N) and G(N, B) are
     * computed, as selected entries of the inverse by MUMPS (MumpsFactorisation, which
     * prunes its elimination tree to them: much cheaper than a back-substitution per new
     * DoF). Nothing of the size of the fluid is stored per band DoF: the solver's memory is
     * the factorisation plus |B|^2 numbers, and B is cut down to the DoFs the points reach
     * whenever those left behind are the larger part of it (a falling solid's band does not
     * grow with the steps). A step then costs two back-substitutions, the
     * products S = P_B G P_B^T and S C, and the LU factorisation of the dense I + S C
     * (size: rows of P); while the solid moves little the LU factors of an earlier step
     * precondition a GMRES on this step's I + S C instead, applied without forming it, and
     * the factors are renewed once the iterations since have cost as much wall time as
     * forming and factorising them did. The solution is
     * that of the exact (J + L) x = r to the GMRES tolerance 1e-12, and the cost does not
     * grow with the solid's stiffness, unlike a factorisation of J + L reused as a
     * preconditioner of the whole system.
     *
     * The same identity can be written in the space of the band instead, with L = E W E^T
     * (E the band's unit columns, W = P_B^T C P_B):
     *
     *   (I + W G) u = W z_B,  x = z - J^{-1} E u,
     *
     * a dense system of size |B|, which depends on the region the solid covers but not on
     * its refinement or degree; its LU factors are reused in the same way (an earlier
     * step's band mapped onto this one's by DoF, DoFs reached since left to the identity),
     * and W is applied through P and C without being formed. Both forms use only the DoFs the
     * points reach in this solve (the band computed so far also holds those of where the solid
     * has been). solve() takes the smaller of the two by an estimate of their flops
     * (CapacitanceSpace::automatic), or the one it is told.
     *
     * P's columns are condensed with the fluid's homogeneous constraints (a hanging node's
     * weight goes to its masters, Dirichlet DoFs drop out), so that x is the solution of
     * the condensed system. The dense work is done on MPI rank 0, where the right-hand
     * sides are gathered for MUMPS; J's factorisation is distributed over the ranks. P is
     * condensed by the ranks that own its DoFs and then known on every rank
     * (condense_rows()), which keep the band's numbering alike.
     */
    class CapacitanceSolver
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      /**
       * When the LU factors of an earlier step's dense system precondition this step's:
       * by_cost (the default), while the iterations since have cost less wall time than
       * forming and factorising it did; always, while the iteration converges (the tests'
       * choice: the same sequence of factorisations on every run and machine); never, a
       * new LU every solve (the answer then does not depend on timings at all).
       */
      enum class LUReuse
      {
        by_cost,
        always,
        never
      };

      /**
       * @p constraints: the fluid's homogeneous constraints. The objects must outlive this
       * one.
       */
      CapacitanceSolver(const AffineConstraints<double> &constraints, TimerOutput &timer);
      ~CapacitanceSolver();

      /**
       * Factorises @p J (which must outlive the factorisation); forgets the columns.
       * Failures of the direct solver or a singular capacitance matrix stop the run
       * (RunAborted).
       */
      void
      factorise(const TrilinosWrappers::SparseMatrix &J);

      /** Sets when an earlier step's LU factors are reused (by_cost unless set). */
      void
      set_lu_reuse(const LUReuse reuse)
      {
        lu_reuse = reuse;
      }

      /** True after factorise(), false after clear(). */
      bool
      is_factorised() const
      {
        return factorisation.is_factorised();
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

      /** The band's size: the DoFs whose rows and columns of G = J^{-1} are held. */
      unsigned int
      band_size() const
      {
        return column_dofs.size();
      }

      /** The band DoFs whose rows and columns of G were computed, since made. */
      std::size_t
      n_columns() const
      {
        return n_computed;
      }

      /** How often the band was cut down to the DoFs the points reached (since made). */
      unsigned int
      n_band_compactions() const
      {
        return n_compactions;
      }

      /**
       * How the dense capacitance systems (either space) were solved since made: the LU
       * factorisations formed, the solves by GMRES preconditioned with the last such
       * factorisation (see iterate_with_reference()), and their iterations.
       */
      std::array<std::size_t, 3>
      dense_system_counts() const
      {
        return {{n_lu, n_reference_solves, n_reference_iterations}};
      }

      /** Memory in MB: J's factorisation (all ranks) and G with its work matrices. */
      double
      memory_mb() const;

    private:
      /** b += P^T C y with (I + S C) y = P z (S = P G P^T; C the middle matrix); z and b
       * full vectors on the host. */
      void
      solve_in_point_space(const SparseMatrix<double> &C,
                           const std::vector<double>  &z,
                           std::vector<double>        &b);

      /** capacitance = I + S C (S = P G P^T), by columns. */
      void
      form_point_space_matrix(const SparseMatrix<double> &C);

      /** A dense system's operator or its preconditioner, dst = A src. */
      using DenseOperator = std::function<void(Vector<double> &, const Vector<double> &)>;

      /**
       * Solves M y = rhs by GMRES (to a relative residual of reference_tolerance)
       * preconditioned by @p reference, which applies the LU factors of the capacitance
       * matrix of the step that last formed one: they stay a close approximation while the
       * solid moves little (iterations of O(n^2) work each, against the O(n^3) of a new
       * LU). False (the caller then forms and factorises the matrix) if it would take more
       * than @p budget seconds of wall time, as predicted from the residual's reduction so
       * far, or more than max_reference_iterations.
       */
      bool
      iterate_with_reference(const DenseOperator  &M,
                             const DenseOperator  &reference,
                             const Vector<double> &rhs,
                             Vector<double>       &y,
                             const double          budget);

      /** b = E u with (I + W G) u = W z_B (W = P^T C P on the band); the LU factors of an
       * earlier step's I + W G reused as in the point space, their band mapped by DoF. */
      void
      solve_in_band_space(const SparseMatrix<double> &C,
                          const std::vector<double>  &z,
                          std::vector<double>        &b);

      /** Computes G's entries for the band DoFs from @p first on (rows and columns). */
      void
      extend_band(const unsigned int first);

      /** G(a, c) in the growing storage. */
      double &
      g(const unsigned int a, const unsigned int c)
      {
        return G[std::size_t(c) * capacity + a];
      }

      /** LU of the capacitance matrix; RunAborted if it is singular. */
      void
      factorise_capacitance(const char *space);

      MumpsFactorisation               factorisation; ///< of J
      const AffineConstraints<double> &constraints;
      TimerOutput                     &timer;

      std::unordered_map<types::global_dof_index, unsigned int> column_of_dof;
      std::vector<types::global_dof_index>                      column_dofs; ///< the band
      /** G(a, c) = (J^{-1})_{dof a, dof c} on the band, column-major with leading
       * dimension @p capacity (doubled when the band outgrows it), on the host. */
      std::vector<double> G;
      unsigned int        capacity      = 0;
      unsigned int        n_compactions = 0; ///< band cut down to what the points reach
      std::size_t         n_computed    = 0; ///< band DoFs whose entries were computed
      /** G on the columns the points reach in this solve, and their DoFs. */
      LAPACKFullMatrix<double>             G_active;
      std::vector<types::global_dof_index> active_dofs;

      CapacitanceSpace last_space = CapacitanceSpace::solid_points;
      unsigned int     last_size  = 0;
      // work matrices, kept between steps: P G^T and S (point space, S by columns), W
      // (band space), the capacitance matrix and its LU factors
      FullMatrix<double>       TT;
      LAPACKFullMatrix<double> S, W, capacitance;

      /** Whether this solve may try the LU factors kept (by lu_reuse and the costs). */
      bool
      may_reuse() const;

      /** The wall time an iteration with them may take before it is given up. */
      double
      reuse_budget() const;

      /** Forgets the LU factors kept for reuse (J, and so G, changed). */
      void
      forget_reference();

      /** Which capacitance matrix's LU factors @p capacitance holds, for reuse. */
      enum class Reference
      {
        none,
        points,
        band
      };
      LUReuse      lu_reuse        = LUReuse::by_cost;
      Reference    reference_space = Reference::none;
      unsigned int reference_size  = 0; ///< their size
      /** For the band: the active index of each of its DoFs at that step. */
      std::unordered_map<types::global_dof_index, unsigned int> reference_index;
      /** The band columns G_active holds (empty: none). */
      std::vector<unsigned int>     g_active_columns;
      static constexpr unsigned int max_reference_iterations = 400;
      static constexpr unsigned int reference_basis_size     = 100; ///< GMRES's restart
      static constexpr double       reference_tolerance      = 1e-12;
      /** Wall time of the last forming and factorising of I + S C, and of the solves with
       * its factors since. */
      double      lu_time                = 0;
      double      reference_time         = 0;
      std::size_t n_lu                   = 0;
      std::size_t n_reference_solves     = 0;
      std::size_t n_reference_iterations = 0;

      /** P, by active column. */
      std::vector<std::vector<std::pair<unsigned int, double>>> rows;
    };
  } // namespace lac
} // namespace ifem
