#pragma once

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/solid_parameters.h>

#include <memory>

namespace ifem
{
  namespace solid
  {
    /**
     * The solid alone, solved for its displacement: static equilibrium
     * f_int(u) = lambda f_ext by Newton's method, and elastodynamics
     * M a + f_int(u) = f_ext by the generalised-alpha scheme of Chung and Hulbert (1993)
     * with Newton on each step. Clamped boundaries from "Solid/Fixed boundary ids", the load
     * is gravity.
     *
     * This is for verifying the solid module (the Turek-Hron CSM tests): in an IFEM scene the
     * solid never solves for its displacement, it moves with the interpolated fluid velocity.
     *
     * The Jacobian (1 - alpha_m)/(beta dt^2) M + (1 - alpha_f) K(u) is factorised with MUMPS
     * at every Newton iteration (the solid is small).
     */
    template <int dim>
    class StructuralSolver
    {
    public:
      StructuralSolver(LagrangianSolid<dim> &solid, const SolidParameters &parameters);

      /**
       * Newton for f_int(u) = load_factor f_ext from the solid's current displacement.
       * Returns the number of iterations; stops the run (RunAborted) if it does not converge.
       */
      unsigned int
      solve_static(const double load_factor);

      /** Starts a dynamic run at rest or from the solid's state: a0 = M^{-1}(f_ext - f_int). */
      void
      initialise_dynamics();

      /** One generalised-alpha step of size @p dt; returns the Newton iterations. */
      unsigned int
      advance(const double dt);

      const Vector<double> &
      acceleration() const
      {
        return a;
      }

      /** Sets the acceleration of the current state (for undoing a step). */
      void
      set_acceleration(const Vector<double> &acceleration)
      {
        a = acceleration;
      }

      /** The residual norm (relative) at the end of the last solve. */
      double
      last_residual() const
      {
        return residual;
      }

    private:
      void
      solve(TrilinosWrappers::SparseMatrix &matrix,
            const Vector<double>           &rhs,
            Vector<double>                 &solution) const;
      void
      zero_constrained(Vector<double> &v) const;

      LagrangianSolid<dim>          &solid;
      const SolidParameters         &parameters;
      AffineConstraints<double>      constraints;
      TrilinosWrappers::SparseMatrix jacobian;
      TrilinosWrappers::SparseMatrix mass;
      Vector<double>                 f_ext;
      Vector<double>                 a;
      double                         residual = 0;

      // generalised-alpha constants
      double alpha_m, alpha_f, beta, gamma;
    };
  } // namespace solid
} // namespace ifem
