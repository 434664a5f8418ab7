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

#include <cmath>
#include <iostream>
#include <map>

#include "../test_output.h"
#include "moving_chain.h"

using namespace ifem;
using test::one_digit;

using test::MovingChain;
using test::N;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  ConditionalOStream               out(std::cout, Utilities::MPI::this_mpi_process(comm) == 0);
  const IndexSet                   owned = MovingChain::owned_rows(comm);

  TrilinosWrappers::SparseMatrix J;
  MovingChain::make_stencil_matrix(J, owned, comm);
  AffineConstraints<double> constraints; // none: P's columns stay as they are
  constraints.close();
  TimerOutput timer(comm, out.get_stream(), TimerOutput::never, TimerOutput::wall_times);

  using Vector = TrilinosWrappers::MPI::Vector;
  Vector r(owned, comm), x(owned, comm);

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
            MovingChain::right_hand_side(r, owned, step);
            solver.solve(L, x, r, space);

            difference = std::max(difference, L.difference_to_direct_solve(x, r, owned, comm));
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
