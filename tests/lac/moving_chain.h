#pragma once

// The model added operator of the lac tests (capacitance_solver, added_operator_gmres): a
// chain of points on a bent line over a 40 x 40 grid of "fluid" DoFs, L = P^T C P with P
// the points' hat-kernel weights and C a stiff chain, moved step by step as an immersed
// solid's operator is; and J, the symmetric 5-point stencil. An optional skew part makes C
// unsymmetric, as the tangent of a law without a strain energy is.

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/lac/added_operator.h>
#include <ifem/lac/mumps_factorisation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace ifem::test
{
  using namespace dealii;

  constexpr unsigned int m        = 40; // grid points per direction
  constexpr unsigned int N        = m * m;
  constexpr unsigned int n_points = 30;

  /** The hat kernel of half-width 2 grid cells, one direction. */
  inline double
  hat(const double d)
  {
    return std::max(0., 1. - std::abs(d) / 2.);
  }

  /**
   * An added operator P^T C P of points on a bent line at step @p step: P's rows are the
   * kernel's weights on the grid nodes, C a stiff chain, with @p skew times the chain's
   * skew-symmetric difference operator added (0: C symmetric). Every rank knows every row.
   */
  class MovingChain : public lac::AddedOperator
  {
  public:
    explicit MovingChain(const unsigned int step, const double skew = 0)
      : skew(skew)
    {
      move_to(step);
    }

    /** P and C of step @p step. */
    void
    move_to(const unsigned int step)
    {
      P.clear();
      for (unsigned int p = 0; p < n_points; ++p)
        {
          const double x = 8 + 0.5 * p + 0.15 * step + 0.37;
          const double y = 20.2 + 0.02 * step * std::sin(0.3 * p);
          for (int j = int(std::floor(y)) - 1; j <= int(std::floor(y)) + 2; ++j)
            for (int i = int(std::floor(x)) - 1; i <= int(std::floor(x)) + 2; ++i)
              if (const double w = hat(x - i) * hat(y - j); w > 0)
                P.add(j * m + i, w);
          P.end_row();
        }
      if (sparsity.n_rows() == 0)
        {
          DynamicSparsityPattern dsp(n_points, n_points);
          for (unsigned int p = 0; p < n_points; ++p)
            for (unsigned int q = (p > 0 ? p - 1 : 0); q <= std::min(p + 1, n_points - 1); ++q)
              dsp.add(p, q);
          sparsity.copy_from(dsp);
          C.reinit(sparsity);
        }
      C                 = 0;
      const double mass = 2., k = 1e3 * (1 + 0.05 * step);
      for (unsigned int p = 0; p < n_points; ++p)
        {
          C.add(p, p, mass);
          if (p + 1 < n_points)
            {
              C.add(p, p, k);
              C.add(p + 1, p + 1, k);
              C.add(p, p + 1, -k + skew);
              C.add(p + 1, p, -k - skew);
            }
        }
    }

    /** dst += P^T C P src: each rank its own entries of dst, from all of src. */
    void
    vmult_add(VectorType &dst, const VectorType &src) const override
    {
      const Vector<double> all(src); // collective: every entry on every rank
      Vector<double>       y(n_points), z(n_points);
      for (unsigned int p = 0; p < n_points; ++p)
        for (std::size_t a = P.offsets[p]; a < P.offsets[p + 1]; ++a)
          y[p] += P.values[a] * all[P.columns[a]];
      C.vmult(z, y);
      const IndexSet owned = dst.locally_owned_elements();
      for (unsigned int p = 0; p < n_points; ++p)
        for (std::size_t a = P.offsets[p]; a < P.offsets[p + 1]; ++a)
          if (owned.is_element(P.columns[a]))
            dst[P.columns[a]] += P.values[a] * z[p];
    }

    unsigned int
    n_factor_rows() const override
    {
      return n_points;
    }

    void
    factor_rows(lac::SparseRows &rows) const override
    {
      rows = P;
    }

    const SparseMatrix<double> &
    middle_matrix() const override
    {
      return C;
    }

    /** J + P^T C P, the rows @p owned, for the direct solve. */
    void
    assemble_sum(TrilinosWrappers::SparseMatrix &A,
                 const IndexSet                 &owned,
                 const MPI_Comm                  comm) const
    {
      std::map<std::pair<unsigned int, unsigned int>, double> L;
      for (unsigned int p = 0; p < n_points; ++p)
        for (auto it = C.begin(p); it != C.end(p); ++it)
          for (std::size_t a = P.offsets[p]; a < P.offsets[p + 1]; ++a)
            for (std::size_t b = P.offsets[it->column()]; b < P.offsets[it->column() + 1]; ++b)
              L[{P.columns[a], P.columns[b]}] += P.values[a] * it->value() * P.values[b];
      TrilinosWrappers::SparsityPattern sp(owned, comm);
      add_stencil_pattern(sp, owned);
      for (const auto &[ij, v] : L)
        if (owned.is_element(ij.first))
          sp.add(ij.first, ij.second);
      sp.compress();
      A.reinit(sp);
      add_stencil(A, owned);
      for (const auto &[ij, v] : L)
        if (owned.is_element(ij.first))
          A.add(ij.first, ij.second, v);
      A.compress(VectorOperation::add);
    }

    /**
     * The largest entry of @p x minus the direct solution of (J + P^T C P) x = @p r (J the
     * stencil, rows @p owned), relative to the direct solution's largest entry.
     */
    double
    difference_to_direct_solve(const TrilinosWrappers::MPI::Vector &x,
                               const TrilinosWrappers::MPI::Vector &r,
                               const IndexSet                      &owned,
                               const MPI_Comm                       comm) const
    {
      TrilinosWrappers::SparseMatrix A;
      assemble_sum(A, owned, comm);
      lac::MumpsFactorisation direct;
      direct.factorise(A, "J + P^T C P");
      TrilinosWrappers::MPI::Vector x_direct(owned, comm);
      direct.solve(x_direct, r);
      TrilinosWrappers::MPI::Vector e = x;
      e -= x_direct;
      return e.linfty_norm() / x_direct.linfty_norm();
    }

    /** The right-hand side of step @p step, its rows @p owned. */
    static void
    right_hand_side(TrilinosWrappers::MPI::Vector &r,
                    const IndexSet                &owned,
                    const unsigned int             step)
    {
      for (const auto i : owned)
        r[i] = std::sin(0.01 * i * (step + 1)) + 0.3;
      r.compress(VectorOperation::insert);
    }

    /** This rank's rows of the grid: a contiguous share of the N. */
    static IndexSet
    owned_rows(const MPI_Comm comm)
    {
      const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
      const unsigned int rank  = Utilities::MPI::this_mpi_process(comm);
      IndexSet           owned(N);
      owned.add_range(N * rank / ranks, N * (rank + 1) / ranks);
      return owned;
    }

    /** J, the stencil matrix, its rows @p owned. */
    static void
    make_stencil_matrix(TrilinosWrappers::SparseMatrix &J,
                        const IndexSet                 &owned,
                        const MPI_Comm                  comm)
    {
      TrilinosWrappers::SparsityPattern sp(owned, comm);
      add_stencil_pattern(sp, owned);
      sp.compress();
      J.reinit(sp);
      add_stencil(J, owned);
      J.compress(VectorOperation::add);
    }

    /** The stencil's entries of the rows @p owned into @p sp. */
    static void
    add_stencil_pattern(TrilinosWrappers::SparsityPattern &sp, const IndexSet &owned)
    {
      for (const auto i : owned)
        for (const auto j : stencil(i))
          sp.add(i, j);
    }

    static std::vector<types::global_dof_index>
    stencil(const types::global_dof_index i)
    {
      const unsigned int                   x = i % m, y = i / m;
      std::vector<types::global_dof_index> s = {i};
      if (x > 0)
        s.push_back(i - 1);
      if (x + 1 < m)
        s.push_back(i + 1);
      if (y > 0)
        s.push_back(i - m);
      if (y + 1 < m)
        s.push_back(i + m);
      return s;
    }

    /** The stencil's values (4.5 on the diagonal, -1 off it) into @p A's rows @p owned. */
    static void
    add_stencil(TrilinosWrappers::SparseMatrix &A, const IndexSet &owned)
    {
      for (const auto i : owned)
        for (const auto j : stencil(i))
          A.add(i, j, i == j ? 4.5 : -1.);
    }

  private:
    const double         skew;
    lac::SparseRows      P;
    SparsityPattern      sparsity;
    SparseMatrix<double> C;
  };
} // namespace ifem::test
