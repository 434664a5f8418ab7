#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace fluid
  {
    /** How the time derivative is discretised. */
    enum class TimeScheme
    {
      steady,         ///< no time derivative: the steady equations, solved by Newton
      backward_euler, ///< first order, A-stable
      bdf2            ///< second order, started with one backward Euler step
    };

    /** How the convective term rho (v . grad) v enters a time step. */
    enum class Convection
    {
      none,   ///< Stokes flow
      newton, ///< fully implicit, Newton iterations on every step
      oseen,  ///< linearised about the extrapolated velocity: one linear solve per step
      imex    ///< explicit with the extrapolated velocity: the matrix is constant
    };

    /** The linear solver for the saddle-point system. */
    enum class LinearSolver
    {
      direct, ///< MUMPS through Amesos (TrilinosWrappers::SolverDirect)
      fgmres  ///< FGMRES, block-triangular preconditioner: AMG on A, pressure mass for S
    };

    /** The form of the viscous term; they differ only in the natural boundary condition. */
    enum class ViscousForm
    {
      laplacian, ///< mu grad v : grad w: do-nothing means mu dv/dn - p n = 0
      symmetric  ///< 2 mu eps(v) : eps(w): do-nothing means sigma n = 0
    };

    /**
     * Everything a user sets about the fluid and its solver: the finite element, the physical
     * constants, the time scheme and convection treatment, the nonlinear and linear solvers.
     * Lives in the subsection "Fluid" of a scene file.
     */
    struct FluidParameters
    {
      /** Declares the entries of "Fluid", each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      /**
       * After parsing: refuses what the patterns let through (a zero viscosity or density),
       * naming the entry, and makes the steady scheme's convection Newton (the steady
       * equations are solved by Newton whatever Convection says, unless it is none).
       */
      void
      check();

      unsigned int velocity_degree = 2;
      unsigned int mapping_degree  = 2;
      double       density         = 1.0;
      double       viscosity       = 1.0;
      ViscousForm  viscous_form    = ViscousForm::laplacian;
      double       grad_div        = 0.0;
      std::string  body_force;       ///< per unit volume, one expression per component, ';'
      std::string  initial_velocity; ///< one expression per component, ';'; empty: rest
      TimeScheme   time_scheme    = TimeScheme::bdf2;
      Convection   convection     = Convection::imex;
      double       imex_cfl_limit = 1; ///< stop an IMEX step above it (0: no check)

      double       nonlinear_tolerance          = 1e-10;
      double       nonlinear_relative_tolerance = 1e-12;
      unsigned int max_nonlinear_iterations     = 20;

      LinearSolver linear_solver             = LinearSolver::direct;
      double       linear_relative_tolerance = 1e-8;
      unsigned int max_linear_iterations     = 500;
      std::string  direct_solver_package     = "Amesos_Mumps";
    };
  } // namespace fluid
} // namespace ifem
