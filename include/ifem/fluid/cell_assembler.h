#pragma once

#include <deal.II/base/function_parser.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>

#include <vector>

namespace ifem
{
  namespace fluid
  {
    /** What the residual and the Jacobian of one step contain. */
    struct StepForm
    {
      double     mass_coefficient = 0; ///< a0 / dt (0 for steady)
      Convection convection       = Convection::none;
      bool       use_history      = false; ///< history and extrapolation vectors are set
    };



    /**
     * The cell terms of the discrete Navier-Stokes equations in Newton form, for the
     * Taylor-Hood element: on one cell, the residual as -R and, when asked, the Jacobian J and
     * the two matrices of the FGMRES path's block preconditioner (doc/fluid.md),
     *
     *   diag(A, M_p / (mu + gamma))   and   diag(M_u, L_p).
     *
     * At a quadrature point the momentum residual is m . phi + T : grad phi + (gamma div u -
     * p) div phi with
     *   - m = rho (a0/dt u + history) + the convection + (- the body force): the terms
     *     without derivatives of the test function (momentum_source()),
     *   - T = mu grad u or mu (grad u + grad u^T) (viscous_flux()),
     * and the continuity residual -q div u; traction boundaries add their load
     * (add_traction()). The Jacobian (add_jacobian()) is their derivative with respect to
     * the iterate; the convection's depends on the scheme (Newton, Oseen, IMEX, none).
     *
     * One object serves a whole cell loop: its FEValues and local arrays are allocated once.
     * NavierStokes::cell_loop() drives it; the solution vectors it reads are ghosted.
     */
    template <int dim>
    class CellAssembler
    {
    public:
      CellAssembler(const FluidParameters         &parameters,
                    const Mapping<dim>            &mapping,
                    const FESystem<dim>           &fe,
                    const BoundaryConditions<dim> &boundary_conditions,
                    const FunctionParser<dim>     *body_force,
                    const StepForm                &form,
                    const bool                     assemble_matrix);

      /**
       * The cell terms of @p cell at the iterate @p iterate, with the @p history (a1 v^n +
       * a2 v^n-1)/dt and the convecting velocity @p extrapolated where the form uses them.
       */
      void
      assemble(const typename DoFHandler<dim>::active_cell_iterator &cell,
               const TrilinosWrappers::MPI::Vector                  &iterate,
               const TrilinosWrappers::MPI::Vector                  &history,
               const TrilinosWrappers::MPI::Vector                  &extrapolated);

      /** Whether the preconditioner's matrices are assembled too (the FGMRES path). */
      bool
      assembles_preconditioner() const
      {
        return assemble_preconditioner;
      }

      /** Whether diag(M_u, L_p) is assembled (the FGMRES path, transient steps). */
      bool
      assembles_pressure_laplace() const
      {
        return assemble_pressure_laplace;
      }

      std::vector<types::global_dof_index> dof_indices;
      Vector<double>                       cell_rhs;            ///< -R
      FullMatrix<double>                   cell_matrix;         ///< J
      FullMatrix<double>                   cell_preconditioner; ///< diag(A, M_p/(mu+gamma))
      FullMatrix<double>                   cell_laplace;        ///< diag(M_u, L_p)

    private:
      /** The iterate, the history and the convecting velocity at a quadrature point. */
      struct PointValues
      {
        Tensor<1, dim> u, history, w;
        Tensor<2, dim> grad_u, grad_w;
        double         p = 0;
      };

      /** Fills phi, grad_phi and the values at quadrature point @p q. */
      void
      evaluate(const unsigned int q, PointValues &values);
      /** m: the time derivative, the convection and the body force at point @p q. */
      Tensor<1, dim>
      momentum_source(const unsigned int q, const PointValues &values) const;
      /** T: the viscous stress without the pressure. */
      Tensor<2, dim>
      viscous_flux(const PointValues &values) const;
      /** Adds -R at point @p q to cell_rhs. */
      void
      add_residual(const unsigned int q, const PointValues &values);
      /** Adds J (and the preconditioner's diag(A, M_p/(mu+gamma))) at point @p q. */
      void
      add_jacobian(const unsigned int q, const PointValues &values);
      /** Adds diag(M_u, L_p) at point @p q. */
      void
      add_pressure_laplace(const unsigned int q);
      /** Adds the load of the traction boundaries of @p cell to cell_rhs. */
      void
      add_traction(const typename DoFHandler<dim>::active_cell_iterator &cell);

      const BoundaryConditions<dim> &boundary_conditions;
      const FunctionParser<dim>     *body_force;
      const StepForm                 form;
      const bool                     assemble_matrix;
      const bool                     assemble_preconditioner;
      const bool                     assemble_pressure_laplace;

      const double rho, mu, gamma, schur_scaling, a0dt;
      const bool   symmetric, has_traction, transient, need_w;

      FEValues<dim>      fe_values;
      FEFaceValues<dim>  fe_face_values;
      const unsigned int dofs_per_cell;

      /**
       * Every shape function of the Taylor-Hood element is nonzero in one component only:
       * the assembler works with its scalar value and gradient and that component (dim:
       * pressure).
       */
      std::vector<unsigned int>   component;
      std::vector<double>         phi;
      std::vector<Tensor<1, dim>> grad_phi;
      std::vector<double>         x_local, h_local, w_local;
      std::vector<Vector<double>> force_values;
    };
  } // namespace fluid
} // namespace ifem
