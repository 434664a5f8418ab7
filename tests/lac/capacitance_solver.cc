// CapacitanceSolver (Woodbury's identity with a factorisation of J alone) against a direct
// sparse solve of the assembled (J + P^T C P) x = r, over a sequence of steps in which the
// added operator moves, as an immersed solid's does:
// - J: the symmetric 5-point stencil on a 40 x 40 grid (rows distributed over the ranks as
//   a fluid matrix's are); P: 30 "points" on a line, each row a 4 x 4 tensor-product hat
//   kernel on the grid nodes around it; C = m I + k (the chain's Laplacian), stiff against J
//   (k = 1e3) as a solid's dt K is.
// - 20 steps; the points move by 0.15 grid cells per step along the line and bend, so the
//   band of grid nodes they reach gains and loses nodes, and every step's P and C differ
//   from the last (C's stiffness grows with the step).
// - Each capacitance space (points, band), with the dense system's LU reused "always" (an
//   earlier step's factors precondition a GMRES on this step's system until that fails)
//   and "never" (an LU per step). Printed: the largest relative difference to the direct
//   solve over the steps (one digit; ABS 1e-9 asserts it below 1e-9: the GMRES tolerance
//   is 1e-12), the LU factorisations formed and the solves with earlier factors (regression
//   values; "always" must form fewer LUs than steps, or the reuse was never exercised),
//   and the band's size (a regression value: 4 x 4 nodes per point, the line's extent).
// Runs on 1 and 2 ranks against the same output.

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/added_operator.h>
#include <ifem/lac/capacitance_solver.h>
#include <ifem/lac/mumps_factorisation.h>

#include <cmath>
#include <iostream>
#include <map>

#include "../test_output.h"

using namespace ifem;
using test::one_digit;

namespace
{
  constexpr unsigned int m        = 40; // grid points per direction
  constexpr unsigned int N        = m * m;
  constexpr unsigned int n_points = 30;

  /** The hat kernel of half-width 2 grid cells, one direction. */
  double
  hat(const double d)
  {
    return std::max(0., 1. - std::abs(d) / 2.);
  }

  /**
   * An added operator P^T C P of points on a bent line at step @p step: P's rows are the
   * kernel's weights on the grid nodes, C a stiff chain. Every rank knows every row (the
   * capacitance solver only asks for the factored form).
   */
  class MovingChain : public lac::AddedOperator
  {
  public:
    explicit MovingChain(const unsigned int step)
    {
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
      DynamicSparsityPattern dsp(n_points, n_points);
      for (unsigned int p = 0; p < n_points; ++p)
        for (unsigned int q = (p > 0 ? p - 1 : 0); q <= std::min(p + 1, n_points - 1); ++q)
          dsp.add(p, q);
      sparsity.copy_from(dsp);
      C.reinit(sparsity);
      const double mass = 2., k = 1e3 * (1 + 0.05 * step);
      for (unsigned int p = 0; p < n_points; ++p)
        {
          C.add(p, p, mass);
          if (p + 1 < n_points)
            {
              C.add(p, p, k);
              C.add(p + 1, p + 1, k);
              C.add(p, p + 1, -k);
              C.add(p + 1, p, -k);
            }
        }
    }

    void
    vmult_add(VectorType &, const VectorType &) const override
    {
      AssertThrow(false, ExcNotImplemented()); // not what the capacitance solver uses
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
      for (const auto i : owned)
        for (const auto j : stencil(i))
          sp.add(i, j);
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
    lac::SparseRows      P;
    SparsityPattern      sparsity;
    SparseMatrix<double> C;
  };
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

  TrilinosWrappers::SparseMatrix J;
  {
    TrilinosWrappers::SparsityPattern sp(owned, comm);
    for (const auto i : owned)
      for (const auto j : MovingChain::stencil(i))
        sp.add(i, j);
    sp.compress();
    J.reinit(sp);
    MovingChain::add_stencil(J, owned);
    J.compress(VectorOperation::add);
  }
  AffineConstraints<double> constraints; // none: P's columns stay as they are
  constraints.close();
  TimerOutput timer(comm, out.get_stream(), TimerOutput::never, TimerOutput::wall_times);

  using Vector = TrilinosWrappers::MPI::Vector;
  Vector r(owned, comm), x(owned, comm), x_direct(owned, comm);

  out << "CapacitanceSolver against a direct solve of J + P^T C P (40 x 40 grid, 30 points, "
         "20 steps)\n";
  for (const auto space :
       {lac::CapacitanceSpace::solid_points, lac::CapacitanceSpace::fluid_band})
    for (const auto reuse :
         {lac::CapacitanceSolver::LUReuse::always, lac::CapacitanceSolver::LUReuse::never})
      {
        lac::CapacitanceSolver solver(constraints, timer);
        solver.set_lu_reuse(reuse);
        solver.factorise(J);
        double difference = 0;
        for (unsigned int step = 0; step < 20; ++step)
          {
            const MovingChain L(step);
            for (const auto i : owned)
              r[i] = std::sin(0.01 * i * (step + 1)) + 0.3;
            r.compress(VectorOperation::insert);
            solver.solve(L, x, r, space);

            TrilinosWrappers::SparseMatrix A;
            L.assemble_sum(A, owned, comm);
            lac::MumpsFactorisation direct;
            direct.factorise(A, "J + P^T C P");
            direct.solve(x_direct, r);
            Vector e = x;
            e -= x_direct;
            difference = std::max(difference, e.linfty_norm() / x_direct.linfty_norm());
          }
        const auto counts = solver.dense_system_counts();
        out << (space == lac::CapacitanceSpace::solid_points ? "points" : "band  ")
            << (reuse == lac::CapacitanceSolver::LUReuse::always ? ", LU reused always: " :
                                                                   ", LU reused never:  ")
            << "largest relative difference " << one_digit(difference) << ", " << counts[0]
            << " LU factorisations, " << counts[1] << " solves with earlier factors; band "
            << solver.band_size() << " DoFs (" << solver.n_columns() << " computed)\n";
      }
}
