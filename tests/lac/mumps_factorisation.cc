// MumpsFactorisation (MUMPS called directly) on an unsymmetric sparse matrix: the 5-point
// convection-diffusion stencil on a 40 x 40 grid, A = 4.5 I - (1 + c) E - (1 - c) W - ...,
// its rows distributed over the ranks as a fluid matrix's are. Every check is against an
// independent expectation:
// - A x = b and A^T x = b: the residuals, computed with the Trilinos matrix (printed with one
//   digit, asserted below 1e-12);
// - five right-hand sides in one solve against five single solves (the same columns to
//   round-off, below 1e-12);
// - selected entries of A^{-1} (a block of 30 columns on 40 rows, as the capacitance
//   solver asks for them) against the same entries of solves with unit vectors (below
//   1e-12), and the block's sum of entries as a regression value (10 digits, the same on 1
//   and 2 ranks), by each method: MUMPS's pruned selected-inverse solve and blocked
//   unit-vector solves, each forced, and the choice by cost in three calls (on 1 rank the
//   pruned solve each time, on 2 each method once, then the cheaper), which the test
//   checks against that rule;
// - the symmetric stencil (no convection) is detected and factorised as L D L^T, with fewer
//   factor entries, its solve's residual and entries of its inverse checked the same way;
// - both matrices given in coordinate form with every entry split into two repeated pairs
//   (the symmetric one by its upper triangle, AMD ordering): the solves' residuals against
//   the assembled matrices (round-off, printed with one digit), and is_symmetric() on each;
// - a singular matrix (a zero row) stops with MUMPS's error named.
// Runs on 1 and 2 ranks against the same output.

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/base/input_error.h>
#include <ifem/lac/mumps_factorisation.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "../test_output.h"

using namespace ifem;
using test::one_digit;

namespace
{
  constexpr unsigned int m = 40; // grid points per direction
  constexpr unsigned int N = m * m;

  void
  build(TrilinosWrappers::SparseMatrix &A,
        const IndexSet                 &owned,
        const MPI_Comm                  comm,
        const bool                      singular,
        const double                    c = 0.4)
  {
    TrilinosWrappers::SparsityPattern sp(owned, comm);
    for (const auto i : owned)
      {
        const unsigned int x = i % m, y = i / m;
        sp.add(i, i);
        if (x > 0)
          sp.add(i, i - 1);
        if (x + 1 < m)
          sp.add(i, i + 1);
        if (y > 0)
          sp.add(i, i - m);
        if (y + 1 < m)
          sp.add(i, i + m);
      }
    sp.compress();
    A.reinit(sp);
    for (const auto i : owned)
      {
        if (singular && i == N / 2)
          continue;
        const unsigned int x = i % m, y = i / m;
        A.set(i, i, 4.5);
        if (x > 0)
          A.set(i, i - 1, -1 - c);
        if (x + 1 < m)
          A.set(i, i + 1, -1 + c);
        if (y > 0)
          A.set(i, i - m, -1 - 0.5 * c);
        if (y + 1 < m)
          A.set(i, i + m, -1 + 0.5 * c);
      }
    A.compress(VectorOperation::insert);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  ConditionalOStream               out(std::cout, Utilities::MPI::this_mpi_process(comm) == 0);
  const unsigned int               ranks = Utilities::MPI::n_mpi_processes(comm);
  const unsigned int               rank  = Utilities::MPI::this_mpi_process(comm);
  IndexSet                         owned(N);
  owned.add_range(N * rank / ranks, N * (rank + 1) / ranks);

  TrilinosWrappers::SparseMatrix A;
  build(A, owned, comm, false);
  lac::MumpsFactorisation lu;
  lu.factorise(A, "the test matrix");
  out << "factorised: size " << lu.size()
      << ", symmetric: " << (lu.is_symmetric() ? "yes" : "no")
      << ", factor entries > 0: " << (lu.factor_entries() > 0 ? "yes" : "no")
      << ", memory > 0: " << (lu.memory_mb() > 0 ? "yes" : "no") << "\n";

  using Vector = TrilinosWrappers::MPI::Vector;
  Vector b(owned, comm), x(owned, comm), r(owned, comm);
  for (const auto i : owned)
    b[i] = std::sin(0.1 * i) + 0.5;
  b.compress(VectorOperation::insert);

  lu.solve(x, b);
  A.vmult(r, x);
  r -= b;
  out << "A x = b: relative residual " << one_digit(r.l2_norm() / b.l2_norm()) << "\n";
  lu.solve(x, b, true);
  A.Tvmult(r, x);
  r -= b;
  out << "A^T x = b: relative residual " << one_digit(r.l2_norm() / b.l2_norm()) << "\n";

  // five right-hand sides in one solve, against single solves
  {
    const unsigned int  k = 5;
    std::vector<double> block(lu.is_host() ? N * k : 0), single;
    for (unsigned int j = 0; j < k && lu.is_host(); ++j)
      for (unsigned int i = 0; i < N; ++i)
        block[j * N + i] = std::cos(0.01 * (j + 1) * i);
    std::vector<double> rhs = block;
    lu.solve_on_host(block, k, false);
    double difference = 0, size = 0;
    for (unsigned int j = 0; j < k; ++j)
      {
        single.assign(lu.is_host() ? rhs.begin() + j * N : rhs.end(),
                      lu.is_host() ? rhs.begin() + (j + 1) * N : rhs.end());
        lu.solve_on_host(single, 1, false);
        for (unsigned int i = 0; i < single.size(); ++i)
          {
            difference = std::max(difference, std::abs(single[i] - block[j * N + i]));
            size       = std::max(size, std::abs(single[i]));
          }
      }
    out << "5 right-hand sides in one solve against 5 solves: relative difference "
        << one_digit(difference / size) << "\n";
  }

  // a block of A^{-1}: columns 700 ... 729, rows 680 ... 719 each
  {
    std::vector<types::global_dof_index>              columns;
    std::vector<std::vector<types::global_dof_index>> rows;
    if (lu.is_host())
      for (unsigned int j = 0; j < 30; ++j)
        {
          columns.push_back(729 - j); // not sorted: the answer keeps the order asked for
          rows.emplace_back();
          for (unsigned int i = 0; i < 40; ++i)
            rows.back().push_back(680 + (7 * i) % 40);
        }
    // the columns by unit-vector solves, the expectation of every method
    std::vector<std::vector<double>> expected(lu.is_host() ? 30 : 0);
    for (unsigned int j = 0; j < 30; ++j)
      {
        std::vector<double> e(lu.is_host() ? N : 0, 0.);
        if (lu.is_host())
          e[729 - j] = 1;
        lu.solve_on_host(e, 1, false);
        for (unsigned int i = 0; lu.is_host() && i < 40; ++i)
          expected[j].push_back(e[rows[j][i]]);
      }
    using Method     = lac::MumpsFactorisation::InverseMethod;
    const auto check = [&](const Method method, const std::string &name) {
      lu.set_inverse_method(method);
      std::vector<std::vector<double>> entries;
      lu.inverse_entries(columns, rows, entries);
      double difference = 0, size = 0, sum = 0;
      for (unsigned int j = 0; lu.is_host() && j < 30; ++j)
        for (unsigned int i = 0; i < 40; ++i)
          {
            difference = std::max(difference, std::abs(entries[j][i] - expected[j][i]));
            size       = std::max(size, std::abs(expected[j][i]));
            sum += entries[j][i];
          }
      out << "30 x 40 entries of A^{-1} (" << name
          << ") against solves with unit vectors: relative difference "
          << one_digit(difference / size) << ", their sum " << std::setprecision(10) << sum
          << "\n";
      return lu.last_inverse_method();
    };
    // by cost: on one rank the pruned solve every time; on several each method once (the
    // pruned solve first; 30 requests are less than its trial of 64), then the one that
    // cost less per column
    std::vector<Method> used;
    for (unsigned int call = 0; call < 3; ++call)
      used.push_back(check(Method::by_cost, "by cost, call " + std::to_string(call + 1)));
    const bool rule = Utilities::MPI::n_mpi_processes(comm) == 1 ?
                        used == std::vector<Method>(3, Method::selected_entries) :
                        (used[0] == Method::selected_entries && used[1] == Method::unit_solves);
    out << "by cost: the methods of the three calls follow the rule for this number of "
           "ranks: "
        << (rule ? "yes" : "no") << "\n";
    // each method forced
    for (const auto &[method, name] : {std::make_pair(Method::selected_entries, "pruned solve"),
                                       std::make_pair(Method::unit_solves, "unit solves")})
      {
        const Method m = check(method, name);
        out << "  used: " << (m == method ? "as set" : "not as set") << "\n";
      }
    lu.set_inverse_method(Method::by_cost);
  }

  // without convection the matrix is symmetric: factorised as L D L^T, the same checks
  {
    TrilinosWrappers::SparseMatrix A_s;
    build(A_s, owned, comm, false, 0.);
    lac::MumpsFactorisation ldlt;
    ldlt.factorise(A_s, "the symmetric test matrix");
    ldlt.solve(x, b);
    A_s.vmult(r, x);
    r -= b;
    out << "symmetric matrix: detected " << (ldlt.is_symmetric() ? "yes" : "no")
        << ", fewer factor entries than the unsymmetric one's: "
        << (ldlt.factor_entries() < lu.factor_entries() ? "yes" : "no")
        << ", A x = b: relative residual " << one_digit(r.l2_norm() / b.l2_norm()) << "\n";
    std::vector<types::global_dof_index>              columns;
    std::vector<std::vector<types::global_dof_index>> rows;
    if (ldlt.is_host())
      for (unsigned int j = 0; j < 10; ++j)
        {
          columns.push_back(800 + 3 * j);
          rows.emplace_back();
          for (unsigned int i = 0; i < 20; ++i)
            rows.back().push_back(790 + i);
        }
    std::vector<std::vector<double>> entries;
    ldlt.inverse_entries(columns, rows, entries);
    double difference = 0, size = 0;
    for (unsigned int j = 0; j < 10; ++j)
      {
        std::vector<double> e(ldlt.is_host() ? N : 0, 0.);
        if (ldlt.is_host())
          e[800 + 3 * j] = 1;
        ldlt.solve_on_host(e, 1, false);
        for (unsigned int i = 0; ldlt.is_host() && i < 20; ++i)
          {
            difference = std::max(difference, std::abs(entries[j][i] - e[rows[j][i]]));
            size       = std::max(size, std::abs(e[rows[j][i]]));
          }
      }
    out << "symmetric matrix: 10 x 20 entries of A^{-1} against unit-vector solves: relative "
           "difference "
        << one_digit(difference / size) << "\n";
  }

  // the matrices given in coordinate form, each entry as two repeated pairs (0.3 and 0.7
  // of it, as J's entry and L's share of it come to the coupled factorisation), the
  // symmetric one by its upper triangle with the AMD ordering: MUMPS sums the pairs, so
  // the solves' residuals against the Trilinos matrices are round-off
  for (const bool symmetric : {false, true})
    {
      TrilinosWrappers::SparseMatrix A_c;
      build(A_c, owned, comm, false, symmetric ? 0. : 0.4);
      std::vector<int>    rows_1, columns_1;
      std::vector<double> values;
      for (const auto i : owned)
        for (auto it = A_c.begin(i); it != A_c.end(i); ++it)
          if (!symmetric || it->column() >= i)
            for (const double share : {0.3, 0.7})
              {
                rows_1.push_back(i + 1);
                columns_1.push_back(it->column() + 1);
                values.push_back(share * it->value());
              }
      lac::MumpsFactorisation coordinate;
      coordinate.factorise(A_c,
                           std::move(rows_1),
                           std::move(columns_1),
                           std::move(values),
                           symmetric,
                           "the test matrix in coordinate form",
                           lac::MumpsFactorisation::Ordering::amd);
      coordinate.solve(x, b);
      A_c.vmult(r, x);
      r -= b;
      out << (symmetric ? "symmetric" : "unsymmetric")
          << " matrix in coordinate form, repeated pairs (AMD): is_symmetric() "
          << (lac::MumpsFactorisation::is_symmetric(A_c) ? "yes" : "no")
          << ", A x = b: relative residual " << one_digit(r.l2_norm() / b.l2_norm()) << "\n";
    }

  // a singular matrix
  {
    TrilinosWrappers::SparseMatrix S;
    build(S, owned, comm, true);
    lac::MumpsFactorisation singular;
    try
      {
        singular.factorise(S, "the singular test matrix");
        out << "singular matrix: factorised (wrong)\n";
      }
    catch (const RunAborted &e)
      {
        out << "singular matrix: " << e.what() << "\n";
      }
  }
}
