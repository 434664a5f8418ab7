// NavierStokes: a time step (BDF coefficients, extrapolation, the stability checks),
// the steady solve, Newton's method, and the linear solves it hands to the direct solver,
// the FGMRES path (lac::SaddlePointSolver) or, with an added operator, the
// lac::AddedOperatorSolver.

#include <deal.II/dofs/dof_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/fluid/navier_stokes.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      using VectorType = TrilinosWrappers::MPI::Vector;
    } // namespace



    std::string
    describe(const FGMRESStatistics &statistics)
    {
      std::ostringstream line;
      line << "  fluid FGMRES: " << statistics.solves << " solves, " << std::fixed
           << std::setprecision(1)
           << double(statistics.iterations) / std::max(statistics.solves, 1u)
           << " iterations per solve (max " << statistics.max_iterations << ")";
      return line.str();
    }



    template <int dim>
    void
    NavierStokes<dim>::factorise_or_prepare()
    {
      if (parameters.linear_solver == LinearSolver::direct)
        {
          TimerOutput::Scope scope(timer, "fluid: factorise (direct)");
          direct_solver.factorise(system_matrix, "the fluid's matrix");
        }
      else
        {
          TimerOutput::Scope             scope(timer, "fluid: build AMG");
          std::vector<std::vector<bool>> modes;
          DoFTools::extract_constant_modes(dof_handler, ComponentMask(dim + 1, true), modes);
          saddle_point_solver.initialize(preconditioner_matrix,
                                         pressure_laplace_matrix,
                                         parameters.density *
                                           factorised_coefficient_for_laplace,
                                         pressure_laplace_constraints,
                                         modes);
        }
    }



    template <int dim>
    void
    NavierStokes<dim>::solve_linear(VectorType       &update,
                                    const VectorType &rhs,
                                    const bool        J_unchanged)
    {
      if (added_operator)
        {
          added_solver->solve(
            system_matrix, J_unchanged, update, rhs, evaluation_point, current_time);
          last_linear_iterations = added_solver->last_iterations();
        }
      else if (parameters.linear_solver == LinearSolver::direct)
        {
          TimerOutput::Scope scope(timer, "fluid: back-substitute (direct)");
          direct_solver.solve(update, rhs);
        }
      else
        {
          TimerOutput::Scope scope(timer, "fluid: FGMRES");
          try
            {
              last_linear_iterations =
                saddle_point_solver.solve(system_matrix,
                                          update,
                                          rhs,
                                          parameters.max_linear_iterations,
                                          parameters.linear_relative_tolerance);
              ++fgmres_counts.solves;
              fgmres_counts.iterations += last_linear_iterations;
              fgmres_counts.max_iterations =
                std::max(fgmres_counts.max_iterations, last_linear_iterations);
            }
          catch (const SolverControl::NoConvergence &e)
            {
              throw RunAborted("fluid: FGMRES did not converge in " +
                               std::to_string(e.last_step) + " iterations (residual " +
                               std::to_string(e.last_residual) +
                               "); raise Fluid/Max linear iterations or use the direct solver");
            }
        }
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::newton(const StepForm &form, const bool stokes_start)
    {
      VectorType &update                = work[0];
      VectorType &iterate               = work[1];
      const bool  nonlinear             = form.convection == Convection::newton;
      double      first_newton_residual = -1;

      for (unsigned int it = 0; it <= parameters.max_nonlinear_iterations; ++it)
        {
          StepForm this_form = form;
          if (stokes_start && it == 0)
            this_form.convection = Convection::none;

          // The matrix depends on the iterate only with Newton, on the step with Oseen.
          const bool matrix_changes = this_form.convection == Convection::newton ||
                                      this_form.convection == Convection::oseen ||
                                      !matrix_is_factorised ||
                                      factorised_coefficient != this_form.mass_coefficient ||
                                      factorised_convection != this_form.convection;

          assemble(this_form, matrix_changes);
          last_residual_norm = system_rhs.l2_norm();
          if (!std::isfinite(last_residual_norm))
            throw RunAborted("fluid: the residual is not finite in the step after t = " +
                             std::to_string(current_time));

          if (this_form.convection == Convection::newton && first_newton_residual < 0)
            first_newton_residual = last_residual_norm;
          if (this_form.convection == Convection::newton &&
              (last_residual_norm < parameters.nonlinear_tolerance ||
               last_residual_norm <
                 parameters.nonlinear_relative_tolerance * first_newton_residual))
            {
              last_form = form;
              return it;
            }
          if (it == parameters.max_nonlinear_iterations)
            break;

          if (matrix_changes)
            {
              factorised_coefficient_for_laplace = this_form.mass_coefficient;
              if (added_operator) // J + L is factorised when needed, J when it stays
                added_solver->matrix_changed();
              else
                factorise_or_prepare();
              matrix_is_factorised   = true;
              factorised_coefficient = this_form.mass_coefficient;
              factorised_convection  = this_form.convection;
            }
          solve_linear(update, system_rhs, !matrix_changes);
          zero_constraints.distribute(update);

          iterate = evaluation_point;
          iterate += update;
          evaluation_point = iterate;

          if (!nonlinear) // one solve is exact for the linear schemes
            {
              last_form = form;
              return 1;
            }
        }
      throw RunAborted("fluid: Newton did not converge in " +
                       std::to_string(parameters.max_nonlinear_iterations) +
                       " iterations at t = " + std::to_string(current_time) +
                       " (last residual " + std::to_string(last_residual_norm) +
                       "); reduce the time step or raise Fluid/Max nonlinear iterations");
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::solve_steady()
    {
      boundary_conditions.set_time(current_time);
      if (body_force)
        body_force->set_time(current_time);
      make_constraints();
      VectorType owned(locally_owned_dofs, mpi_communicator);
      owned = present_solution;
      current_constraints.distribute(owned);
      evaluation_point = owned;

      StepForm form;
      form.mass_coefficient = 0;
      form.convection       = parameters.convection;
      form.use_history      = false;
      const unsigned int its =
        newton(form, form.convection == Convection::newton /*Stokes initial guess*/);
      check_finite(evaluation_point, current_time);
      present_solution = evaluation_point;
      old_solution     = evaluation_point;
      accept_solution();
      return its;
    }



    template <int dim>
    unsigned int
    NavierStokes<dim>::advance(const double dt)
    {
      Assert(dt > 0, ExcMessage("the time step must be positive"));
      const double new_time = current_time + dt;
      boundary_conditions.set_time(new_time);
      if (body_force)
        body_force->set_time(new_time);
      if (boundary_conditions.dirichlet_is_time_dependent() || n_steps_taken == 0)
        {
          TimerOutput::Scope scope(timer, "fluid: boundary values");
          make_constraints();
        }

      // BDF coefficients (variable step) and the extrapolation of the same order
      // BDF2 after the backward Euler start step(s) (set_impulsive_start_steps())
      const bool bdf2 = parameters.time_scheme == TimeScheme::bdf2 &&
                        n_steps_taken >= backward_euler_start_steps();
      double a0 = 1, a1 = -1, a2 = 0, e1 = 1, e2 = 0;
      if (bdf2)
        {
          const double omega = dt / last_dt;
          a0                 = (1 + 2 * omega) / (1 + omega);
          a1                 = -(1 + omega);
          a2                 = omega * omega / (1 + omega);
          e1                 = 1 + omega;
          e2                 = -omega;
        }

      // history = (a1 v^n + a2 v^n-1) / dt, extrapolated = e1 v^n + e2 v^n-1
      VectorType &owned     = work[0];
      VectorType &owned_old = work[1];
      VectorType &h         = work[2];
      owned                 = present_solution;
      owned_old             = old_solution;
      h                     = owned;
      h *= a1 / dt;
      if (a2 != 0)
        h.add(a2 / dt, owned_old);
      history = h;
      owned *= e1;
      if (e2 != 0)
        owned.add(e2, owned_old);
      extrapolated = owned;
      current_constraints.distribute(owned);
      evaluation_point = owned;

      StepForm form;
      form.mass_coefficient  = a0 / dt;
      form.convection        = parameters.convection;
      form.use_history       = true;
      const unsigned int its = newton(form, false);
      check_finite(evaluation_point, new_time);
      if (parameters.convection == Convection::imex && parameters.imex_cfl_limit > 0)
        {
          // above the limit and growing by more than 10 % in a step: the growth of an
          // instability (a stable run at a large CFL number, which viscosity allows, keeps
          // it steady)
          const double cfl = cfl_of(evaluation_point, dt);
          if (n_steps_taken > 0 && cfl > parameters.imex_cfl_limit && cfl > 1.1 * last_cfl)
            {
              std::ostringstream message;
              message << "fluid: the CFL number grew from " << std::setprecision(3) << last_cfl
                      << " to " << cfl << " in the step to t = " << new_time
                      << ", above Fluid/IMEX CFL limit = " << parameters.imex_cfl_limit
                      << ": the run is unstable (the explicit IMEX convection, or the "
                         "coupling of an immersed solid). Use a smaller time step or "
                         "Fluid/Convection = oseen";
              throw RunAborted(message.str());
            }
          last_cfl = cfl;
        }

      old_solution     = present_solution;
      present_solution = evaluation_point;
      last_dt          = dt;
      current_time     = new_time;
      ++n_steps_taken;
      accept_solution();
      return its;
    }



    template void
    NavierStokes<2>::factorise_or_prepare();
    template void
    NavierStokes<2>::solve_linear(VectorType &, const VectorType &, const bool);
    template unsigned int
    NavierStokes<2>::newton(const StepForm &, const bool);
    template unsigned int
    NavierStokes<2>::solve_steady();
    template unsigned int
    NavierStokes<2>::advance(const double);
    template void
    NavierStokes<3>::factorise_or_prepare();
    template void
    NavierStokes<3>::solve_linear(VectorType &, const VectorType &, const bool);
    template unsigned int
    NavierStokes<3>::newton(const StepForm &, const bool);
    template unsigned int
    NavierStokes<3>::solve_steady();
    template unsigned int
    NavierStokes<3>::advance(const double);
  } // namespace fluid
} // namespace ifem
