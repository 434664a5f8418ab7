#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/convergence_table.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <ifem/base/grid_description.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/flow_functionals.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene.h>
#include <ifem/app/scene_input.h>

namespace ifem
{
  namespace app
  {
    /**
     * A scene of kind "fluid": Navier-Stokes alone on the "Fluid grid", steady or in time,
     * with its flow functionals as a CSV time series, VTU/PVD output, errors against an exact
     * solution (optionally on several refinements, with rates) and a timing summary.
     */
    template <int dim>
    class FluidScene : public Scene
    {
    public:
      /** The scene @p input describes (which must outlive it). */
      FluidScene(const SceneInput &input, const RunOptions &options);

      void
      run();

    private:
      struct Run;

      /** One run on the mesh of @p cycle (refined @p cycle times if Verification says so). */
      void
      run_cycle(const unsigned int cycle);
      void
      run_cycle(const unsigned int cycle, TimerOutput &timer);

      /** The time step of @p cycle (halved each cycle if Verification says so). */
      double
      time_step(const unsigned int cycle) const;

      /** The time steps to the end time; returns their number. */
      unsigned int
      run_steps(Run &run, const double dt, Timer &wall_clock, TimerOutput &timer);

      /** A row of the functionals at @p t in the CSV table. */
      void
      record_functionals(Run &run, const double t, TimerOutput &timer) const;

      /** The functionals' last values, on one line. */
      void
      print_functionals(const Run &run) const;

      const GridDescription         &grid;
      const fluid::FluidParameters  &fluid_parameters;
      fluid::BoundaryConditions<dim> boundary_conditions;
      fluid::FlowFunctionals<dim>    functionals;
      ConvergenceTable               convergence;
    };
  } // namespace app
} // namespace ifem
