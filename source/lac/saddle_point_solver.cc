#include <deal.II/lac/solver_gmres.h>

#include <ifem/lac/saddle_point_solver.h>

namespace ifem
{
  namespace lac
  {
    BlockTriangularPreconditioner::BlockTriangularPreconditioner(
      const TrilinosWrappers::SparseMatrix    &system_matrix,
      const TrilinosWrappers::PreconditionAMG &amg,
      const TrilinosWrappers::PreconditionAMG *laplace_amg,
      const AffineConstraints<double>         &laplace_constraints,
      const double                             laplace_coefficient,
      const IndexSet                          &owned_pressure_dofs,
      const IndexSet                          &owned_dofs,
      const MPI_Comm                           comm)
      : system_matrix(system_matrix)
      , amg(amg)
      , laplace_amg(laplace_amg)
      , laplace_constraints(laplace_constraints)
      , laplace_coefficient(laplace_coefficient)
      , owned_pressure_dofs(owned_pressure_dofs)
      , tmp(owned_dofs, comm)
      , tmp2(owned_dofs, comm)
      , tmp3(owned_dofs, comm)
    {
    }



    void
    BlockTriangularPreconditioner::vmult(VectorType &dst, const VectorType &src) const
    {
      // pressure part: z_p = -(mu + gamma) M_p^{-1} r_p - (rho a0/dt) L_p^{-1} r_p
      tmp = 0;
      for (const auto i : owned_pressure_dofs)
        tmp(i) = src(i);
      tmp.compress(VectorOperation::insert);
      amg.vmult(dst, tmp);
      if (laplace_amg)
        {
          laplace_amg->vmult(tmp3, tmp);
          laplace_constraints.set_zero(tmp3);
        }
      tmp = 0;
      for (const auto i : owned_pressure_dofs)
        tmp(i) = -dst(i) - (laplace_amg ? laplace_coefficient * tmp3(i) : 0.0);
      tmp.compress(VectorOperation::insert);
      // velocity part: r_u - B^T z_p
      system_matrix.vmult(tmp2, tmp);
      tmp2.sadd(-1.0, 1.0, src);
      for (const auto i : owned_pressure_dofs)
        tmp2(i) = 0;
      tmp2.compress(VectorOperation::insert);
      amg.vmult(dst, tmp2);
      for (const auto i : owned_pressure_dofs)
        dst(i) = tmp(i);
      dst.compress(VectorOperation::insert);
    }



    void
    SaddlePointSolver::initialize(const TrilinosWrappers::SparseMatrix &preconditioner_matrix,
                                  const TrilinosWrappers::SparseMatrix &pressure_laplace_matrix,
                                  const double                          coefficient,
                                  const std::vector<std::vector<bool>> &constant_modes)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = false;
      data.higher_order_elements = true;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      data.constant_modes        = constant_modes;
      amg                        = std::make_unique<TrilinosWrappers::PreconditionAMG>();
      amg->initialize(preconditioner_matrix, data);
      laplace_coefficient = coefficient;
      if (coefficient != 0)
        {
          if (!laplace_amg) // L_p and M_u do not change with the step
            {
              TrilinosWrappers::PreconditionAMG::AdditionalData ldata;
              ldata.elliptic              = true;
              ldata.higher_order_elements = true;
              ldata.constant_modes        = constant_modes;
              laplace_amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
              laplace_amg->initialize(pressure_laplace_matrix, ldata);
            }
        }
      else
        laplace_amg.reset();
    }



    void
    SaddlePointSolver::clear()
    {
      amg.reset();
      laplace_amg.reset();
      laplace_coefficient = 0;
    }



    unsigned int
    SaddlePointSolver::solve(const TrilinosWrappers::SparseMatrix &K,
                             VectorType                           &x,
                             const VectorType                     &b,
                             const AffineConstraints<double>      &laplace_constraints,
                             const IndexSet                       &owned_pressure_dofs,
                             const unsigned int                    max_iterations,
                             const double                          relative_tolerance) const
    {
      SolverControl            control(max_iterations, relative_tolerance * b.l2_norm());
      SolverFGMRES<VectorType> solver(control, SolverFGMRES<VectorType>::AdditionalData(100));
      BlockTriangularPreconditioner preconditioner(K,
                                                   *amg,
                                                   laplace_amg.get(),
                                                   laplace_constraints,
                                                   laplace_coefficient,
                                                   owned_pressure_dofs,
                                                   b.locally_owned_elements(),
                                                   b.get_mpi_communicator());
      x = 0;
      solver.solve(K, x, b, preconditioner);
      return control.last_step();
    }
  } // namespace lac
} // namespace ifem
