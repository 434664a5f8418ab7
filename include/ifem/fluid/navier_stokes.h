#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q_cache.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/cell_assembler.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/lac/added_operator.h>
#include <ifem/lac/added_operator_solver.h>
#include <ifem/lac/direct_solver.h>
#include <ifem/lac/saddle_point_solver.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_set>

namespace ifem
{
  namespace fluid
  {
    /** Counts of the FGMRES path's linear solves over a run. */
    struct FGMRESStatistics
    {
      unsigned int solves         = 0;
      unsigned int iterations     = 0; ///< summed over the solves
      unsigned int max_iterations = 0;
    };

    /** "  fluid FGMRES: N solves, I iterations per solve (max M)", a summary line. */
    std::string
    describe(const FGMRESStatistics &statistics);



    /**
     * Incompressible Navier-Stokes on a fixed Eulerian mesh with the Taylor-Hood pair
     * Q(k)^dim x Q(k-1):
     *
     *   rho (dv/dt + v . grad v) - div sigma(v, p) = f,   div v = 0,
     *
     * with Dirichlet (any component mask), traction and do-nothing boundaries. Time
     * stepping is backward Euler or BDF2 (variable step), or the steady equations. The
     * convective term is fully implicit (Newton), linearised (Oseen) or explicit (IMEX).
     *
     * Every step is written as Newton's method on the residual R(x) of the discrete
     * equations: J dx = -R(x), x += dx, with x first set to the extrapolated velocity and the
     * step's Dirichlet values. For the linear schemes one iteration is exact. J only changes
     * when the scheme needs it: with IMEX (or Stokes) it depends on rho a0/dt alone, so it is
     * assembled and factorised once and every later step costs one residual assembly and
     * one back-substitution.
     *
     * The system is one Trilinos matrix (the pressure DoFs are known as an IndexSet) so that
     * the direct solver (MUMPS) can factorise it. The FGMRES path assembles in addition the
     * block-diagonal matrices diag(A, M_p / (mu+gamma)) and diag(M_u, L_p) of its
     * preconditioner (see doc/fluid.md).
     *
     * The class owns the fluid's DoFHandler, constraints, matrices and solution history; the
     * triangulation belongs to the caller (the coupling will put particles on it).
     */
    template <int dim>
    class NavierStokes
    {
    public:
      NavierStokes(parallel::distributed::Triangulation<dim> &triangulation,
                   const FluidParameters                     &parameters,
                   BoundaryConditions<dim>                   &boundary_conditions,
                   TimerOutput                               &timer);
      ~NavierStokes();

      /**
       * Distributes DoFs, builds constraints and the sparsity pattern, sets v = 0 at
       * @p start_time (with the Dirichlet values of that time).
       */
      void
      setup(const double start_time = 0);

      /**
       * Refines and coarsens the triangulation as its cells' flags say (set by the caller),
       * carries the solution and its history level (BDF2's v^{n-1}) to the new mesh
       * (parallel::distributed::SolutionTransfer: exact where cells are only refined, since
       * the coarse Taylor-Hood fields are in the refined space), and rebuilds what depends
       * on the mesh: the mapping's cache, DoFs, constraints (hanging nodes; Dirichlet data
       * at the current time for the present state), sparsity and matrices; the next step
       * factorises anew. The time, the step count and the BDF2 start are kept. Collective.
       * Not while an added operator is set (the caller rebuilds it, and the coupling, on the
       * new mesh).
       */
      void
      execute_refinement();

      /** Sets the solution (and its history) to @p velocity (dim+1 components, p ignored). */
      void
      set_initial_velocity(const Function<dim> &velocity);

      /**
       * The largest difference, over the DoFs of prescribed velocity, between the initial
       * velocity (zero unless set_initial_velocity() was called) and the Dirichlet data at
       * the start time, relative to the larger of the two fields' maxima; 0 when they
       * agree. Nonzero means an impulsive start: the velocity jumps in the first step.
       */
      double
      impulsive_start() const
      {
        return start_mismatch;
      }

      /**
       * After an impulsive start, BDF2 takes its first @p n steps with backward Euler
       * (default 1, as after any start). Summed over the steps, BDF2's time derivative
       * misses half of the velocity change of the step before its first one: harmless
       * when that change is a pressure gradient (the jump of the fluid alone, absorbed by
       * the pressure), not when it is the response of a dense immersed solid (the
       * semi-implicit coupling's first step), which takes n = 2 (doc/fluid.md).
       */
      void
      set_impulsive_start_steps(const unsigned int n)
      {
        impulsive_start_steps = n;
      }

      /** The steps BDF2 takes with backward Euler at the start of this run. */
      unsigned int
      backward_euler_start_steps() const
      {
        return start_mismatch > 0 ? impulsive_start_steps : 1;
      }

      /**
       * Solves the steady equations by Newton from a Stokes initial guess. Returns the
       * number of Newton iterations. Throws RunAborted if Newton does not converge.
       */
      unsigned int
      solve_steady();

      /**
       * Advances from the current time to @p new_time = time() + dt. Returns the number of
       * nonlinear iterations (1 for the linear schemes).
       */
      unsigned int
      advance(const double dt);

      /**
       * A nodal force (one entry per DoF, owned entries, no ghosts) that is added to the
       * right-hand side of the momentum equation in every following step, until it is set
       * to nullptr: the immersed solid's spread interaction force (Eq. 23b, 23c). Its
       * entries on hanging nodes are condensed onto their masters and those on Dirichlet
       * DoFs dropped, so that b . v is the same for every v that satisfies the constraints.
       * The vector must live as long as it is set. The matrix is not touched.
       */
      void
      set_nodal_force(const TrilinosWrappers::MPI::Vector *force)
      {
        nodal_force = force;
      }

      /**
       * An operator L added to the momentum equation of every following step (L v in the
       * residual, L in the Jacobian), until it is set to nullptr: the semi-implicit IFEM
       * coupling's Phi^T C Phi. It may change from step to step; the systems are then solved
       * by GMRES preconditioned with a factorisation of (J + L) that is renewed as
       * @p settings say. Needs the direct linear solver (InputError otherwise). The operator
       * must live as long as it is set.
       */
      void
      set_added_operator(const lac::AddedOperator      *op,
                         const lac::AddedOperatorSolve &settings = {});

      /** What the solves with an added operator cost since it was set. */
      using AddedOperatorStatistics = lac::AddedOperatorSolver::Statistics;
      const AddedOperatorStatistics &
      added_operator_statistics() const
      {
        static const AddedOperatorStatistics none;
        return added_solver ? added_solver->statistics() : none;
      }

      /**
       * The state a time step starts from: the solution and its history. A copy is
       * enough to take a step back (the IFEM solver does when its guards fail) or to
       * restart a run.
       */
      struct State
      {
        TrilinosWrappers::MPI::Vector present; ///< ghosted
        TrilinosWrappers::MPI::Vector old;     ///< ghosted
        double                        time    = 0;
        double                        last_dt = 0;
        unsigned int                  n_steps = 0;
      };

      /** The current state (copies). */
      State
      get_state() const;

      /** Returns to @p state (taken from this object, or of the same mesh and numbering). */
      void
      set_state(const State &state);

      /** The velocity and pressure without ghost entries (a copy). */
      void
      copy_solution(TrilinosWrappers::MPI::Vector &owned) const;

      /** The locally owned DoFs (for vectors of the same layout as the solution). */
      const IndexSet &
      locally_owned_dofs_set() const
      {
        return locally_owned_dofs;
      }

      /** The time of the current solution. */
      double
      time() const
      {
        return current_time;
      }

      /** The l2 norm of the last step's residual before its last update. */
      double
      last_residual() const
      {
        return last_residual_norm;
      }

      /** FGMRES iterations of the last linear solve (0 with the direct solver). */
      unsigned int
      linear_iterations() const
      {
        return last_linear_iterations;
      }

      /** Counts of the FGMRES path's solves over the run (all 0 with the direct solver). */
      const FGMRESStatistics &
      fgmres_statistics() const
      {
        return fgmres_counts;
      }

      /**
       * The CFL number of the current solution for a step @p dt: the maximum over cells of
       * |v| dt k / h, h the cell's smallest vertex distance and k the velocity degree.
       */
      double
      cfl_number(const double dt) const;

      /** Force the fluid exerts on boundary @p id (volume-integral form, see the .cc). */
      Tensor<1, dim>
      boundary_force(const types::boundary_id id) const;

      /** Pressure at @p point (any rank may own it); an InputError if it is outside. */
      double
      pressure_at(const Point<dim> &point) const;

      /**
       * The kinetic energy per unit density, (1/2) int |v|^2, and ||div v||_L2 of the
       * current solution. Collective.
       */
      std::pair<double, double>
      energy_and_divergence() const;

      /** L2 error of velocity, H1 seminorm error of velocity and L2 error of pressure. */
      std::array<double, 3>
      errors_against(const Function<dim> &exact_solution) const;

      /** Adds velocity, pressure, vorticity (and subdomain) to @p data_out. */
      void
      attach_output(DataOut<dim> &data_out) const;

      const DoFHandler<dim> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      const Mapping<dim> &
      get_mapping() const
      {
        return mapping;
      }

      const FESystem<dim> &
      get_fe() const
      {
        return fe;
      }

      /** The current solution, with ghost entries; a pinned pressure is shifted to mean 0. */
      const TrilinosWrappers::MPI::Vector &
      solution() const
      {
        return pin_pressure ? normalised_solution : present_solution;
      }

      types::global_dof_index
      n_dofs() const
      {
        return dof_handler.n_dofs();
      }

      /** The number of velocity and pressure DoFs. */
      std::pair<types::global_dof_index, types::global_dof_index>
      n_dofs_per_field() const
      {
        return {n_velocity_dofs, dof_handler.n_dofs() - n_velocity_dofs};
      }

      /** True when the pressure is fixed only up to a constant (and is normalised to mean 0).
       */
      bool
      pressure_is_pinned() const
      {
        return pin_pressure;
      }

      /**
       * Adds @p factor times @p b (owned entries) condensed like the cell terms to @p dst: a
       * hanging node's share goes to its masters, a Dirichlet DoF's is dropped. This is what a
       * nodal force (set_nodal_force()) contributes to the equations. @p dst needs a
       * compress(add) afterwards (masters may be owned by another rank).
       */
      void
      add_condensed(const TrilinosWrappers::MPI::Vector &b,
                    const double                         factor,
                    TrilinosWrappers::MPI::Vector       &dst) const;

      /**
       * The constraints of a velocity-pressure update: hanging nodes, homogeneous Dirichlet
       * values, and the pinned pressure DoF when the pressure is fixed only up to a constant.
       */
      const AffineConstraints<double> &
      homogeneous_constraints() const
      {
        return zero_constraints;
      }

    private:
      /**
       * What depends on the mesh: the mapping's cache, DoFs, index sets, constraints,
       * sparsity patterns, matrices and vectors (sized, not set).
       */
      void
      setup_mesh_dependent();
      void
      make_constraints();
      /** impulsive_start() of the owned vector @p initial, before the constraints are set. */
      double
      mismatch_with_dirichlet_data(const TrilinosWrappers::MPI::Vector &initial) const;
      /** The CFL number of the ghosted solution @p ghosted at the time step @p dt. */
      double
      cfl_of(const TrilinosWrappers::MPI::Vector &ghosted, const double dt) const;
      /**
       * The one cell loop of the discrete equations: for each locally owned cell with
       * filter(cell), the cell residual (as -R) and, if @p assemble_matrix, the Jacobian
       * (and the preconditioner matrices of the FGMRES path), computed by a CellAssembler
       * and handed to action(assembler). assemble() and boundary_force() differ only in the
       * filter and the action.
       */
      template <typename CellFilter, typename CellAction>
      void
      cell_loop(const StepForm   &form,
                const bool        assemble_matrix,
                const CellFilter &filter,
                const CellAction &action) const;
      /**
       * Adds the entries of the cells' couplings between components c and d for which
       * @p couples(c, d) holds (default: the system matrix, all but pressure-pressure) to
       * @p sparsity, with the homogeneous constraints condensed (not compressed).
       */
      void
      make_system_sparsity(
        TrilinosWrappers::SparsityPattern                                 &sparsity,
        const std::function<bool(const unsigned int, const unsigned int)> &couples =
          [](const unsigned int c, const unsigned int d) {
            return c != dim || d != dim;
          }) const;
      /** The system matrix (if asked) and the right-hand side -R of Newton's method. */
      void
      assemble(const StepForm &form, const bool assemble_matrix);
      /** Factorises J (direct) or builds the AMG hierarchies of the FGMRES path. */
      void
      factorise_or_prepare();
      /**
       * J update = rhs by the direct solver or FGMRES (with an added operator: J + L, by
       * the AddedOperatorSolver; @p J_unchanged: J is the matrix of the previous solve).
       */
      void
      solve_linear(TrilinosWrappers::MPI::Vector       &update,
                   const TrilinosWrappers::MPI::Vector &rhs,
                   const bool                           J_unchanged);
      /**
       * Newton's method on the step's residual from evaluation_point (the Stokes operator in
       * the first iteration if @p stokes_start); returns the iterations.
       */
      unsigned int
      newton(const StepForm &form, const bool stokes_start);
      /** Throws RunAborted if @p ghosted holds a NaN or Inf (at @p time). */
      void
      check_finite(const TrilinosWrappers::MPI::Vector &ghosted, const double time) const;
      /** Makes normalised_solution from a new present_solution. */
      void
      accept_solution();
      double
      mean_pressure(const TrilinosWrappers::MPI::Vector &ghosted) const;

      parallel::distributed::Triangulation<dim> &triangulation;
      const FluidParameters                     &parameters;
      BoundaryConditions<dim>                   &boundary_conditions;
      TimerOutput                               &timer;
      MPI_Comm                                   mpi_communicator;

      FESystem<dim>      fe;
      MappingQCache<dim> mapping; ///< MappingQ(degree), evaluated once on the fixed mesh
      DoFHandler<dim>    dof_handler;

      IndexSet                  locally_owned_dofs;
      IndexSet                  locally_relevant_dofs;
      IndexSet                  owned_pressure_dofs;
      types::global_dof_index   n_velocity_dofs = 0;
      bool                      pin_pressure    = false;
      AffineConstraints<double> zero_constraints;    ///< hanging nodes, homogeneous Dirichlet
      AffineConstraints<double> current_constraints; ///< hanging nodes, Dirichlet at time t

      TrilinosWrappers::SparseMatrix system_matrix;
      TrilinosWrappers::SparseMatrix preconditioner_matrix;   ///< diag(A, M_p/(mu+gamma))
      TrilinosWrappers::SparseMatrix pressure_laplace_matrix; ///< diag(M_u, L_p)
      AffineConstraints<double>      pressure_laplace_constraints;
      TrilinosWrappers::MPI::Vector  system_rhs;

      TrilinosWrappers::MPI::Vector present_solution; ///< ghosted, at current_time
      TrilinosWrappers::MPI::Vector old_solution;     ///< ghosted, at current_time - dt_old
      TrilinosWrappers::MPI::Vector history;          ///< ghosted: (a1 v^n + a2 v^n-1)/dt
      TrilinosWrappers::MPI::Vector extrapolated;     ///< ghosted: the convecting velocity
      TrilinosWrappers::MPI::Vector evaluation_point; ///< ghosted: current Newton iterate
      /** Owned work vectors of the time step (allocated once in setup()). */
      mutable std::array<TrilinosWrappers::MPI::Vector, 3> work;

      /** The direct solver of the package Fluid/Direct solver package names. */
      lac::DirectSolver      direct_solver;
      lac::SaddlePointSolver saddle_point_solver;    ///< FGMRES path
      double factorised_coefficient_for_laplace = 0; ///< a0/dt of the Cahouet-Chabard term
      unsigned int     last_linear_iterations   = 0;
      FGMRESStatistics fgmres_counts;

      double       current_time           = 0;
      double       last_cfl               = 0; ///< of the last IMEX step
      double       last_dt                = 0;
      unsigned int n_steps_taken          = 0;
      double       start_mismatch         = 0; ///< impulsive_start()
      unsigned int impulsive_start_steps  = 1; ///< set_impulsive_start_steps()
      double       last_residual_norm     = 0;
      double       factorised_coefficient = -1; ///< a0/dt of the matrix in the solver
      Convection   factorised_convection  = Convection::none;
      bool         matrix_is_factorised   = false;
      StepForm     last_form; ///< for boundary_force()
      std::unique_ptr<FunctionParser<dim>> body_force;

      TrilinosWrappers::MPI::Vector        normalised_solution;   ///< ghosted, pressure mean 0
      const TrilinosWrappers::MPI::Vector *nodal_force = nullptr; ///< set_nodal_force()

      const lac::AddedOperator *added_operator = nullptr;
      std::unique_ptr<lac::AddedOperatorSolver>
        added_solver; ///< from the first operator set on (kept over regrids)
      mutable std::unique_ptr<DataPostprocessor<dim>> vorticity_postprocessor;
      mutable Vector<float>                           subdomain_indicator;

      /** Where pressure_at() found a point (the mesh is fixed, so this is done once). */
      struct PointLocation
      {
        Point<dim>                                     point;
        typename DoFHandler<dim>::active_cell_iterator cell;
        Point<dim>                                     unit_point;
        bool                                           owned = false;
      };
      mutable std::vector<PointLocation> point_cache;

      /** What boundary_force() needs of a boundary, found on its first call. */
      struct BoundaryForceData
      {
        bool                                                         initialised = false;
        std::array<std::unordered_set<types::global_dof_index>, dim> dofs; ///< per component
        std::set<unsigned int> cells; ///< active_cell_index of owned cells holding them
      };
      mutable std::map<types::boundary_id, BoundaryForceData> boundary_force_data;
    };
  } // namespace fluid
} // namespace ifem
