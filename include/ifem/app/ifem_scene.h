#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <limits>

#include <ifem/app/run_options.h>
#include <ifem/app/scene.h>
#include <ifem/app/scene_output.h>
#include <ifem/app/scene_input.h>

#include <ifem/base/grid_description.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/explicit_coupling_bound.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/mesh_adaptation_parameters.h>
#include <ifem/ifem/solid_quantities.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>

namespace ifem
{
  namespace app
  {
    /**
     * A scene of kind "ifem": the solid of "Solid grid" immersed in the fluid of "Fluid
     * grid", coupled by IFEMSolver. It reports the sizes, the kernel's support, the spacing
     * ratio and the explicit-coupling time-step bound at start-up; writes the fluid, the
     * deformed solid with its stresses and the particles as VTU/PVD series (those named in
     * Output/Fields), and a CSV time series of the solid's quantities of interest (centroid
     * position and velocity, area or volume, tracked nodes); and stops with the last good
     * state written when a guard of the solver fails.
     */
    template <int dim>
    class IFEMScene : public Scene
    {
    public:
      /** The scene @p input describes (which must outlive it). */
      IFEMScene(const SceneInput &input, const RunOptions &options);

      void
      run();

    private:
      struct Model;

      /** The maxima over the steps of the power and momentum identities' mismatches. */
      struct IdentityMismatch
      {
        double power    = 0; ///< |F.v_s - b.v| / |F.v_s|
        double momentum = 0; ///< |sum_J b_J - sum_I F_I| / |sum_I F_I|

        /** Takes in the last step of @p solver. */
        void
        add(const IFEMSolver<dim> &solver);
      };

      /** What the mesh adaptation did over the run (the summary line). */
      struct AdaptationRecord
      {
        unsigned int regrids = 0, passes = 0;
        unsigned int min_cells = std::numeric_limits<unsigned int>::max(), max_cells = 0;

        /** Takes in the mesh of @p fluid after @p passes passes. */
        void
        add(const fluid::NavierStokes<dim> &fluid, const unsigned int passes);

        /** The four counts, for a checkpoint, and back. */
        std::vector<double>
        to_array() const;
        void
        from_array(const std::vector<double> &counts);
      };

      /** The indices of the output series (SceneOutput::add_series()). */
      static constexpr unsigned int fluid_series = 0, solid_series = 1, particle_series = 2;

      /** Builds, runs and reports on one run. */
      void
      run(TimerOutput &timer);

      /**
       * Builds the fluid, the solid, the coupling and the IFEM solver, and prints their
       * start-up lines.
       */
      void
      build(Model &model, TimerOutput &timer);

      /**
       * The time step (Time/Time step, or from the explicit coupling's bound), after the
       * estimates of the bound and the sign-flip eigenvalue and the start-up report on the
       * coupling; refuses (InputError) an explicit coupling that they show unstable.
       */
      double
      choose_time_step(Model &model, TimerOutput &timer);

      /** The guard of the explicit coupling: InputError naming the way out. */
      void
      check_explicit_time_step(const ExplicitCouplingBound &bound, const double dt) const;

      /** The time loop, from the start or a checkpoint, with its output and reports. */
      void
      run_steps(Model &model, const double dt, Timer &wall_clock, TimerOutput &timer);

      /**
       * Continues from the checkpoint (Checkpoint/Resume): the solver's state (with the
       * adapted mesh), the output series and the adaptation's counts, then the fluid grid
       * refined as Checkpoint/Refine fluid on resume says; returns the step it was written
       * after. With Checkpoint/Refine solid on resume the checkpoint's solid state is first
       * moved onto this scene's finer solid (IFEMSolver::refine_checkpoint_solid()).
       */
      unsigned int
      resume(IFEMSolver<dim>                   &solver,
             const solid::LagrangianSolid<dim> &solid,
             const fluid::NavierStokes<dim>    &fluid,
             SceneOutput<dim>                  &output,
             const std::vector<double>         &signature,
             AdaptationRecord                  &adaptation);

      /** The line of a run stopped (RunAborted) after @p time: where its last good state is. */
      void
      print_stop(const double time, const SceneOutput<dim> &output);

      /** The progress line after @p step of size @p dt. */
      void
      print_progress(const unsigned int              step,
                     const double                    dt,
                     const fluid::NavierStokes<dim> &fluid,
                     const AdaptationRecord         &adaptation,
                     const SolidQuantities<dim>     &quantities,
                     const std::vector<double>      &qoi,
                     const std::vector<double>      &body_row,
                     const Timer                    &wall_clock);

      /** Writes the fields of Output/Fields as a record of their series. */
      void
      write_fields(Model &model, SceneOutput<dim> &output) const;

      /** The closing lines: the identities, the semi-implicit solves, the wall time.
       * @p n_steps: the run's steps from its start; @p steps_run: those this process took
       * (fewer after Checkpoint/Resume), which the wall time per step is over. */
      void
      print_summary(const fluid::NavierStokes<dim> &fluid,
                    const IFEMSolver<dim>          &solver,
                    const IdentityMismatch         &mismatch,
                    const AdaptationRecord         &adaptation,
                    const Timer                    &wall_clock,
                    TimerOutput                    &timer,
                    const unsigned int              n_steps,
                    const unsigned int              steps_run);

      const GridDescription                 &fluid_grid;
      const GridDescription                 &solid_grid;
      const fluid::FluidParameters          &fluid_parameters;
      fluid::BoundaryConditions<dim>         boundary_conditions;
      const solid::MaterialParameters       &material_parameters;
      const solid::SolidParameters          &solid_parameters;
      const coupling::CouplingParameters    &coupling_parameters;
      const IFEMParameters                  &ifem_parameters;
      const MeshAdaptationParameters        &mesh_adaptation;
      const fluid::FlowFunctionalParameters &flow_functionals;
    };
  } // namespace app
} // namespace ifem
