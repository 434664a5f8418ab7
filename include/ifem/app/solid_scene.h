#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <ifem/base/grid_description.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene_parameters.h>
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
    class SolidScene
    {
    public:
      SolidScene(ParameterHandler      &prm,
                 const SceneParameters &scene,
                 const RunOptions      &options);

      void
      run();

    private:
      void
      run(TimerOutput &timer);

      const SceneParameters    &scene;
      const RunOptions         &options;
      MPI_Comm                  mpi_communicator;
      ConditionalOStream        pcout;
      GridDescription           grid;
      solid::MaterialParameters material_parameters;
      solid::SolidParameters    solid_parameters;
    };
  } // namespace app
} // namespace ifem
