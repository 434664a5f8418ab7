#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/vector.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/step_agreement.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene.h>
#include <ifem/app/scene_input.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>

namespace ifem
{
  namespace app
  {
    /**
     * A scene of kind "solid": the Lagrangian solid alone on the "Solid grid", clamped on
     * "Solid/Fixed boundary ids" and loaded by gravity, in static equilibrium or in time
     * (generalised-alpha). It builds no fluid and no coupling. The tracked points' displacement
     * goes to a CSV series and the deformed solid with its stresses to VTU/PVD.
     */
    template <int dim>
    class SolidScene : public Scene
    {
    public:
      /** The scene @p input describes (which must outlive it). */
      SolidScene(const SceneInput &input, const RunOptions &options);

      void
      run();

    private:
      struct Run;

      /** Builds the solid and its solver, runs the analysis, reports. */
      void
      run(TimerOutput &timer);

      /** The load steps of the static analysis; @p last_good: the last converged state. */
      void
      run_static(Run            &run,
                 StepAgreement  &agreement,
                 Vector<double> &last_good,
                 TimerOutput    &timer);

      /** The time steps of the dynamic analysis. */
      void
      run_dynamic(Run &run, StepAgreement &agreement, Timer &wall_clock, TimerOutput &timer);

      const GridDescription           &grid;
      const solid::MaterialParameters &material_parameters;
      const solid::SolidParameters    &solid_parameters;
    };
  } // namespace app
} // namespace ifem
