#pragma once

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/lac/direct_solver.h>

#include <functional>
#include <memory>
#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * Whether the explicit coupling (the paper's Section 2.6) is stable at a given time step:
   * the largest generalised eigenvalue of the mode that flips sign every step.
   *
   * The explicit interaction force of Eq. 23a at step n+1 is -(1 - rho/rho_s) m_I a_I with
   * a_I = (v_I^n - v_I^{n-1}) / dt, plus the elastic force -K (x^n - X) at the positions
   * x^n = x^{n-1} + dt v_I^n, with v_I = (Phi v)_I. Spread, it enters the fluid's step as
   * -Phi^T (M_e (v^n - v^{n-1}) / dt + K (x^n - X)) with M_e = diag((1 - rho/rho_s) m_I).
   * For a velocity mode v^n = z^n w, backward Euler in the fluid,
   * rho M (z - 1) z + dt mu A z^2 = -Phi^T (M_e (z - 1) + dt^2 K z^2 / (z - 1)) Phi, and
   * BDF2, with rho M (3 z^2 - 4 z + 1) / 2 on the left, have the root z = -1 exactly when
   *
   *     Phi^T G Phi w = S w,   G = M_e + dt^2 K / 4,   S = c rho M + dt mu A / 2,
   *
   * c = 1 (backward Euler), 2 (BDF2), on discretely divergence-free w (M the velocity mass
   * matrix, A the vector Laplacian, the fluid's homogeneous constraints). The estimate is
   * the largest lambda of Phi^T G Phi w = lambda S w: the explicit coupling is unstable at
   * this time step when lambda > 1. With M_e alone and a mode that diagonalises M, A and
   * Phi^T M_e Phi together (eigenvalues rho, k mu and r rho), this is the exact limit
   * r < c + dt mu k / (2 rho); with K alone and backward Euler it is the symplectic Euler
   * limit omega dt < 2 of the solid's modes as the fluid carries them. So the estimate
   * holds the excess inertia and the elasticity together (near the excess-inertia limit
   * the elastic bound shrinks), the fluid's viscosity damps the short modes (a smaller
   * time step damps less: lambda of M_e grows as dt falls), incompressibility adds the
   * surrounding fluid's mass to the long ones, and nothing depends on how the solid's
   * points sample the kernel. Convection is left out, and BDF2's weak growth of undamped
   * elastic modes (roots near z = 1, doc/stability.md) is not this criterion.
   *
   * Computed with Lanczos' method (full reorthogonalisation) for P G, P = Phi S^-1 Phi^T,
   * which is self-adjoint in the inner product of G (symmetric, positive semidefinite):
   * one direct solve with S per step, S assembled and factorised once. Collective.
   */
  struct SignFlipEstimate
  {
    double       ratio      = 0; ///< lambda, the largest eigenvalue (0: G vanishes)
    double       residual   = 0; ///< the Ritz pair's residual / lambda at the last step
    unsigned int iterations = 0; ///< Lanczos steps (direct solves with S)
  };



  /**
   * The solid-side operator G of SignFlipEigenvalue: Gx = G x for vectors over the solid
   * points (entry dim I + c, as the coupling's solid vectors), the same on every rank.
   */
  using SolidOperator = std::function<void(const Vector<double> &x, Vector<double> &Gx)>;



  /**
   * The operator S = c rho M + dt mu A / 2 of the fluid @p fluid (density @p rho, viscosity
   * @p mu, time step @p dt; c = 2 with BDF2 when @p bdf2, 1 with backward Euler), assembled
   * and factorised once (by lac::DirectSolver with @p direct_solver_package, as Fluid/Direct
   * solver package), and the largest
   * lambda of Phi^T G Phi w = lambda S w for any G of the solid's points: largest().
   */
  template <int dim>
  class SignFlipEigenvalue
  {
  public:
    SignFlipEigenvalue(const fluid::NavierStokes<dim>        &fluid,
                       const coupling::CouplingOperator<dim> &coupling,
                       const double                           rho,
                       const double                           mu,
                       const double                           dt,
                       const bool                             bdf2,
                       const std::string                     &direct_solver_package);

    /**
     * lambda for the solid-side operator @p G (symmetric positive semidefinite), by at
     * most @p max_iterations Lanczos steps (at least 10), stopping when the Ritz pair's
     * residual falls below @p tolerance times lambda (an eigenvalue lies within it).
     * Collective.
     */
    SignFlipEstimate
    largest(const SolidOperator &G,
            const unsigned int   max_iterations = 100,
            const double         tolerance      = 1e-3) const;

  private:
    /** result = Phi S^-1 Phi^T f over the solid points. */
    void
    apply(const Vector<double> &f, Vector<double> &result) const;

    const fluid::NavierStokes<dim>        &fluid;
    const coupling::CouplingOperator<dim> &coupling;
    TrilinosWrappers::SparseMatrix         matrix;
    mutable lac::DirectSolver              solver; ///< of matrix, which it outlives
    mutable TrilinosWrappers::MPI::Vector  spread, rhs, solution;
  };
} // namespace ifem
