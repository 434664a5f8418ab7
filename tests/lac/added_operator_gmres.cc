// The GMRES path of AddedOperatorSolver (the semi-implicit coupling's `Semi-implicit solver =
// gmres`) against a direct solve of the assembled (J + P^T C P) x = r, over 20 steps of the
// moving, stiff chain of capacitance_solver.cc (tests/lac/moving_chain.h), with one operator
// object moved step by step as the immersed solid's is, so that a factorisation is reused
// until a solve takes more than 10 iterations:
// - C symmetric: J + L is factorised as it is (L D L^T), none with C's symmetric part;
// - C with a skew part (0.3 of the chain's stiffness, as the tangent of a law without a
//   strain energy has): with MUMPS the factorisation, GMRES's preconditioner, takes C's
//   symmetric part (every factorisation, asserted by "all"), and GMRES still converges to
//   the unsymmetric system's solution; with Amesos_Klu the true J + L is factorised (none);
// - C with a skew part 30 times the chain's stiffness and GMRES limited to 12 iterations:
//   the first solve fails with the factorisation of C's symmetric part and is repeated with
//   the true J + L factorised (1 solve repeated), and every later
//   factorisation is of the true J + L ("some" of them with the symmetric part: the first).
// Printed: the largest relative difference to the direct solve over the steps (one digit;
// ABS 1e-9 asserts it below 1e-9: GMRES's tolerance is 1e-12 relative), which factorisations
// took C's symmetric part (independent: all, none, or the first only), the solves repeated
// with the true J + L, and the factorisations and GMRES iterations (regression values).
// Runs on 1 and 2 ranks against the same output.

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/added_operator.h>
#include <ifem/lac/added_operator_solver.h>

#include <cmath>
#include <iostream>
#include <string>

#include "../test_output.h"
#include "moving_chain.h"

using namespace ifem;
using test::MovingChain;
using test::N;
using test::one_digit;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  ConditionalOStream               out(std::cout, Utilities::MPI::this_mpi_process(comm) == 0);
  const IndexSet                   owned    = MovingChain::owned_rows(comm);
  const IndexSet                   relevant = complete_index_set(N);

  const auto make_sparsity = [&](TrilinosWrappers::SparsityPattern &sp) {
    MovingChain::add_stencil_pattern(sp, owned);
  };
  TrilinosWrappers::SparseMatrix J;
  MovingChain::make_stencil_matrix(J, owned, comm);
  AffineConstraints<double> constraints; // none: P's columns stay as they are
  constraints.close();
  ConditionalOStream quiet(std::cout, false);
  TimerOutput        timer(comm, quiet, TimerOutput::never, TimerOutput::wall_times);

  using Vector = TrilinosWrappers::MPI::Vector;
  Vector r(owned, comm), x(owned, comm), start(owned, comm);

  out << "AddedOperatorSolver's GMRES path against a direct solve of J + P^T C P (40 x 40 "
         "grid, 30 points, 20 steps)\n";
  lac::AddedOperatorSolve settings;
  settings.path               = lac::SemiImplicitPath::gmres;
  settings.relative_tolerance = 1e-12;
  // renewed after a solve of more than 10 iterations: a rule that does not depend on the
  // machine's timing (the automatic one measures), so that the counts are reproducible
  settings.refactorisation_iterations = 10;
  for (const auto &[skew, package] :
       std::vector<std::pair<double, std::string>>{{0., "Amesos_Mumps"},
                                                   {300., "Amesos_Mumps"},
                                                   {300., "Amesos_Klu"},
                                                   {3e4, "Amesos_Mumps"}})
    {
      settings.max_iterations = skew > 1e3 ? 12 : 100;
      MovingChain              L(0, skew);
      lac::AddedOperatorSolver solver(
        constraints, owned, relevant, comm, package, make_sparsity, timer);
      solver.set_operator(L, settings);
      double difference = 0;
      for (unsigned int step = 0; step < 20; ++step)
        {
          L.move_to(step);
          MovingChain::right_hand_side(r, owned, step);
          solver.solve(J, step > 0, x, r, start, step);

          difference = std::max(difference, L.difference_to_direct_solve(x, r, owned, comm));
        }
      const auto &stats = solver.statistics();
      out << (skew == 0 ? "C symmetric,        " : "C with a skew part, ") << package
          << ": largest relative difference " << one_digit(difference)
          << "; factorisations with C's symmetric part: "
          << (stats.symmetrised == 0                    ? "none" :
              stats.symmetrised == stats.factorisations ? "all" :
                                                          "some")
          << "; " << stats.factorisations << " factorisations, " << stats.solves << " solves, "
          << stats.iterations << " GMRES iterations, " << stats.unsymmetric_retries
          << " solves repeated with the true J + L\n";
    }
}
