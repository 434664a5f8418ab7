#include <deal.II/lac/solver_gmres.h>

#include <ifem/lac/saddle_point_solver.h>

namespace ifem
{
  namespace lac
  {
    BlockTriangularPreconditioner::BlockTriangularPreconditioner(
      const TrilinosWrappers::SparseMatrix    &system_matrix,
      const BlockExtraction                   &blocks,
      const TrilinosWrappers::PreconditionAMG &velocity_amg,
      const TrilinosWrappers::PreconditionAMG &mass_amg,
      const TrilinosWrappers::PreconditionAMG *laplace_amg,
      const std::vector<unsigned int>         &laplace_zero,
      const double                             laplace_coefficient,
      const IndexSet                          &owned_dofs,
      const MPI_Comm                           comm)
      : system_matrix(system_matrix)
      , blocks(blocks)
      , velocity_amg(velocity_amg)
      , mass_amg(mass_amg)
      , laplace_amg(laplace_amg)
      , laplace_zero(laplace_zero)
      , laplace_coefficient(laplace_coefficient)
      , full(owned_dofs, comm)
      , full_product(owned_dofs, comm)
      , r_p(blocks.owned(BlockExtraction::pressure), comm)
      , z_p(blocks.owned(BlockExtraction::pressure), comm)
      , t_p(blocks.owned(BlockExtraction::pressure), comm)
      , r_u(blocks.owned(BlockExtraction::velocity), comm)
      , z_u(blocks.owned(BlockExtraction::velocity), comm)
    {
    }



    void
    BlockTriangularPreconditioner::vmult(VectorType &dst, const VectorType &src) const
    {
      // pressure part: z_p = -(mu + gamma) M_p^{-1} r_p - (rho a0/dt) L_p^{-1} r_p
      blocks.gather(src, BlockExtraction::pressure, r_p);
      mass_amg.vmult(z_p, r_p);
      if (laplace_amg)
        {
          laplace_amg->vmult(t_p, r_p);
          double *t = t_p.begin();
          for (const unsigned int k : laplace_zero)
            t[k] = 0;
          z_p.add(laplace_coefficient, t_p);
        }
      z_p *= -1;
      // velocity part: z_u = A^{-1} (r_u - B^T z_p), B^T z_p from K [0; z_p]
      full = 0;
      blocks.scatter(z_p, BlockExtraction::pressure, full);
      system_matrix.vmult(full_product, full);
      full_product.sadd(-1.0, 1.0, src);
      blocks.gather(full_product, BlockExtraction::velocity, r_u);
      velocity_amg.vmult(z_u, r_u);
      blocks.scatter(z_u, BlockExtraction::velocity, dst);
      blocks.scatter(z_p, BlockExtraction::pressure, dst);
    }



    void
    SaddlePointSolver::reinit(const IndexSet &owned_dofs,
                              const IndexSet &owned_pressure_dofs,
                              const MPI_Comm  comm)
    {
      clear();
      blocks = std::make_unique<BlockExtraction>(owned_dofs, owned_pressure_dofs, comm);
    }



    void
    SaddlePointSolver::initialize(const TrilinosWrappers::SparseMatrix &preconditioner_matrix,
                                  const TrilinosWrappers::SparseMatrix &pressure_laplace_matrix,
                                  const double                          coefficient,
                                  const AffineConstraints<double>      &laplace_constraints,
                                  const std::vector<std::vector<bool>> &constant_modes)
    {
      AssertThrow(blocks, ExcMessage("SaddlePointSolver::initialize before reinit"));
      // A: the velocity components' constant modes; not symmetric with Newton's convection
      blocks->extract(preconditioner_matrix, BlockExtraction::velocity, velocity_matrix);
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = false;
      data.higher_order_elements = true;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      data.constant_modes = blocks->restrict_modes(constant_modes, BlockExtraction::velocity);
      velocity_amg        = std::make_unique<TrilinosWrappers::PreconditionAMG>();
      velocity_amg->initialize(velocity_matrix, data);

      blocks->extract(preconditioner_matrix, BlockExtraction::pressure, mass_matrix);
      TrilinosWrappers::PreconditionAMG::AdditionalData mass_data;
      mass_data.elliptic = false;
      mass_amg           = std::make_unique<TrilinosWrappers::PreconditionAMG>();
      mass_amg->initialize(mass_matrix, mass_data);

      laplace_coefficient = coefficient;
      if (coefficient != 0)
        {
          if (!laplace_amg) // L_p does not change with the step
            {
              blocks->extract(pressure_laplace_matrix,
                              BlockExtraction::pressure,
                              laplace_matrix);
              TrilinosWrappers::PreconditionAMG::AdditionalData ldata;
              ldata.elliptic = true;
              laplace_amg    = std::make_unique<TrilinosWrappers::PreconditionAMG>();
              laplace_amg->initialize(laplace_matrix, ldata);
              laplace_zero =
                blocks->pressure_positions_where([&](const types::global_dof_index i) {
                  return laplace_constraints.is_constrained(i);
                });
            }
        }
      else
        laplace_amg.reset();
    }



    void
    SaddlePointSolver::clear()
    {
      velocity_amg.reset();
      mass_amg.reset();
      laplace_amg.reset();
      velocity_matrix.clear();
      mass_matrix.clear();
      laplace_matrix.clear();
      laplace_zero.clear();
      laplace_coefficient = 0;
      blocks.reset();
    }



    unsigned int
    SaddlePointSolver::solve(const TrilinosWrappers::SparseMatrix &K,
                             VectorType                           &x,
                             const VectorType                     &b,
                             const unsigned int                    max_iterations,
                             const double                          relative_tolerance) const
    {
      SolverControl            control(max_iterations, relative_tolerance * b.l2_norm());
      SolverFGMRES<VectorType> solver(control, SolverFGMRES<VectorType>::AdditionalData(100));
      BlockTriangularPreconditioner preconditioner(K,
                                                   *blocks,
                                                   *velocity_amg,
                                                   *mass_amg,
                                                   laplace_amg.get(),
                                                   laplace_zero,
                                                   laplace_coefficient,
                                                   b.locally_owned_elements(),
                                                   b.get_mpi_communicator());
      x = 0;
      solver.solve(K, x, b, preconditioner);
      return control.last_step();
    }
  } // namespace lac
} // namespace ifem
