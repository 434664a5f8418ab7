#include <deal.II/numerics/vector_tools.h>

#include <deal.II/base/function.h>

#include <ifem/base/collective.h>
#include <ifem/base/input_error.h>
#include <ifem/solid/structural_solver.h>

#include <cmath>
#include <sstream>

namespace ifem
{
  namespace solid
  {
    template <int dim>
    StructuralSolver<dim>::StructuralSolver(LagrangianSolid<dim>  &solid,
                                            const SolidParameters &parameters)
      : solid(solid)
      , parameters(parameters)
    {
      const auto                  &dof_handler = solid.get_dof_handler();
      std::set<types::boundary_id> ids;
      for (const auto id : solid.get_triangulation().get_boundary_ids())
        ids.insert(id);
      for (const auto id : parameters.fixed_boundary_ids)
        {
          IFEM_CHECK_INPUT(ids.count(id),
                           "Solid/Fixed boundary ids: the solid mesh has no boundary id " +
                             std::to_string(id));
          VectorTools::interpolate_boundary_values(solid.get_mapping(),
                                                   dof_handler,
                                                   id,
                                                   Functions::ZeroFunction<dim>(dim),
                                                   constraints);
        }
      constraints.close();
      solid.reinit_matrix(jacobian, constraints);
      solid.gravity_force(parameters.gravity, f_ext);
      a.reinit(solid.n_dofs());

      // Chung-Hulbert parameters from the spectral radius at infinite frequency, or
      // Newmark's average acceleration rule
      const double rho = parameters.spectral_radius;
      alpha_m          = parameters.newmark ? 0. : (2 * rho - 1) / (rho + 1);
      alpha_f          = parameters.newmark ? 0. : rho / (rho + 1);
      gamma            = 0.5 - alpha_m + alpha_f;
      beta             = 0.25 * (1 - alpha_m + alpha_f) * (1 - alpha_m + alpha_f);
    }



    template <int dim>
    void
    StructuralSolver<dim>::zero_constrained(Vector<double> &v) const
    {
      for (const auto &line : constraints.get_lines())
        v[line.index] = 0;
    }



    template <int dim>
    void
    StructuralSolver<dim>::solve(TrilinosWrappers::SparseMatrix &matrix,
                                 const Vector<double>           &rhs,
                                 Vector<double>                 &solution) const
    {
      const IndexSet               &owned = solid.locally_owned_dofs();
      const MPI_Comm                comm  = matrix.get_mpi_communicator();
      TrilinosWrappers::MPI::Vector b(owned, comm), x(owned, comm);
      for (const auto i : owned)
        b[i] = rhs[i];
      b.compress(VectorOperation::insert);
      SolverControl                  control(1, 0);
      TrilinosWrappers::SolverDirect direct(
        control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Mumps"));
      direct.solve(matrix, x, b);
      solution.reinit(rhs.size());
      for (const auto i : owned)
        solution[i] = x[i];
      sum_over_ranks(solution, comm);
    }



    template <int dim>
    unsigned int
    StructuralSolver<dim>::solve_static(const double load_factor)
    {
      Vector<double> &u = solid.displacement;
      Vector<double>  f_int, r, du;
      double          reference = load_factor * f_ext.l2_norm();
      for (unsigned int it = 0; it <= parameters.max_iterations; ++it)
        {
          solid.assemble_tangent(u, 1., constraints, jacobian, f_int);
          r = f_ext;
          r *= load_factor;
          r -= f_int;
          zero_constrained(r);
          const double norm = r.l2_norm();
          if (reference == 0)
            reference = norm > 0 ? norm : 1;
          residual = norm / reference;
          if (!std::isfinite(norm))
            throw RunAborted("solid static Newton: the residual is not finite");
          if (residual <= parameters.tolerance)
            return it;
          if (it == parameters.max_iterations)
            break;
          solve(jacobian, r, du);
          zero_constrained(du);
          u += du;
          // at the round-off floor of the residual, the update decides
          if (du.l2_norm() <= parameters.tolerance * u.l2_norm())
            return it + 1;
        }
      std::ostringstream message;
      message << "solid static Newton did not converge in " << parameters.max_iterations
              << " iterations at load factor " << load_factor << " (relative residual "
              << residual << "); use more Solid/Load steps";
      throw RunAborted(message.str());
    }



    template <int dim>
    void
    StructuralSolver<dim>::initialise_dynamics()
    {
      solid.reinit_matrix(mass, constraints);
      solid.assemble_mass(parameters.lumped_mass, constraints, mass);
      Vector<double> f_int;
      solid.internal_force(solid.displacement, f_int);
      Vector<double> r = f_ext;
      r -= f_int;
      zero_constrained(r);
      solve(mass, r, a);
      zero_constrained(a);
    }



    template <int dim>
    unsigned int
    StructuralSolver<dim>::advance(const double dt)
    {
      Vector<double>      &u     = solid.displacement;
      Vector<double>      &v     = solid.velocity;
      const Vector<double> u_old = u, v_old = v, a_old = a;
      const IndexSet      &owned = solid.locally_owned_dofs();
      const MPI_Comm       comm  = mass.get_mpi_communicator();

      // predictor: a_{n+1} = 0 in the Newmark update
      Vector<double> u_new = u_old;
      u_new.add(dt, v_old, dt * dt * (0.5 - beta), a_old);

      Vector<double>                u_af, a_new, a_am, f_int, r, du, ma(u.size());
      TrilinosWrappers::MPI::Vector a_am_owned(owned, comm), m_a(owned, comm);
      double                        reference = 0;
      // a_{n+1} of the Newmark displacement update, and the accepted step
      auto acceleration_of = [&](const Vector<double> &u_next) {
        a_new = u_next;
        a_new -= u_old;
        a_new.add(-dt, v_old, -dt * dt * (0.5 - beta), a_old);
        a_new /= beta * dt * dt;
      };
      auto accept = [&]() {
        acceleration_of(u_new);
        u = u_new;
        a = a_new;
        v = v_old;
        v.add(dt * (1 - gamma), a_old, dt * gamma, a_new);
        solid.time += dt;
      };
      for (unsigned int it = 0; it <= parameters.max_iterations; ++it)
        {
          // the alpha-levels
          acceleration_of(u_new);
          u_af = u_old;
          u_af.sadd(alpha_f, 1 - alpha_f, u_new);
          a_am = a_old;
          a_am.sadd(alpha_m, 1 - alpha_m, a_new);

          solid.assemble_tangent(u_af, 1 - alpha_f, constraints, jacobian, f_int);
          jacobian.add((1 - alpha_m) / (beta * dt * dt), mass);
          for (const auto i : owned)
            a_am_owned[i] = a_am[i];
          a_am_owned.compress(VectorOperation::insert);
          mass.vmult(m_a, a_am_owned);
          ma = 0;
          for (const auto i : owned)
            ma[i] = m_a[i];
          sum_over_ranks(ma, comm);
          r = f_ext;
          r -= f_int;
          r -= ma;
          zero_constrained(r);
          const double norm = r.l2_norm();
          if (it == 0)
            reference = std::max(norm, f_ext.l2_norm());
          if (reference == 0)
            reference = 1;
          residual = norm / reference;
          if (!std::isfinite(norm))
            throw RunAborted("solid dynamics: the residual is not finite at t = " +
                             std::to_string(solid.time));
          if (residual <= parameters.tolerance)
            {
              accept();
              return it;
            }
          if (it == parameters.max_iterations)
            break;
          solve(jacobian, r, du);
          zero_constrained(du);
          u_new += du;
          if (it > 0 && du.l2_norm() <= parameters.tolerance * u_new.l2_norm())
            {
              // at the round-off floor of the residual: accept with this update
              accept();
              return it + 1;
            }
        }
      std::ostringstream message;
      message << "solid dynamics: Newton did not converge in " << parameters.max_iterations
              << " iterations at t = " << solid.time + dt << " (relative residual " << residual
              << "); reduce Time/Time step";
      throw RunAborted(message.str());
    }



    template class StructuralSolver<2>;
    template class StructuralSolver<3>;
  } // namespace solid
} // namespace ifem
