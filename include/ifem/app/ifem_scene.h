#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <ifem/base/grid_description.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene_parameters.h>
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
    class IFEMScene
    {
    public:
      IFEMScene(ParameterHandler &prm, const SceneParameters &scene, const RunOptions &options);

      void
      run();

    private:
      void
      run(TimerOutput &timer);

      const SceneParameters         &scene;
      const RunOptions              &options;
      MPI_Comm                       mpi_communicator;
      ConditionalOStream             pcout;
      GridDescription                fluid_grid;
      GridDescription                solid_grid;
      fluid::FluidParameters         fluid_parameters;
      fluid::BoundaryConditions<dim> boundary_conditions;
      solid::MaterialParameters      material_parameters;
      solid::SolidParameters         solid_parameters;
      coupling::CouplingParameters   coupling_parameters;
      IFEMParameters                 ifem_parameters;
    };
  } // namespace app
} // namespace ifem
