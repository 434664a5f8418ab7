#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ifem/app/scene_parameters.h>
#include <ifem/base/grid_description.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/flow_functionals.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/mesh_adaptation_parameters.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>

namespace ifem
{
  namespace app
  {
    /**
     * Everything a scene file may set: one object per subsection group, each entry bound to
     * its member when add_parameters() declares it, so that parsing the file fills them and
     * nothing reads the ParameterHandler afterwards. `--print-parameters` lists them all,
     * whatever the scene's kind; scene.check() and check_modules() refuse what the patterns
     * cannot see, the latter for the modules the scene's kind builds.
     *
     * The object must not move while a handler it was added to parses (it is not copyable).
     */
    struct SceneInput
    {
      SceneInput();
      SceneInput(const SceneInput &) = delete;
      SceneInput &
      operator=(const SceneInput &) = delete;

      /** Declares every entry of every group in @p prm. */
      void
      add_parameters(ParameterHandler &prm);

      /**
       * After parsing: the checks of the modules that scene.kind builds (fluid: the fluid;
       * solid: the material and the solid; ifem: all three and the mesh adaptation).
       */
      void
      check_modules();

      SceneParameters                    scene;
      GridDescription                    fluid_grid;
      fluid::FluidParameters             fluid;
      fluid::BoundaryConditionParameters boundary_conditions;
      fluid::FlowFunctionalParameters    flow_functionals;
      GridDescription                    solid_grid;
      solid::MaterialParameters          material;
      solid::SolidParameters             solid;
      coupling::CouplingParameters       coupling;
      IFEMParameters                     ifem;
      MeshAdaptationParameters           mesh_adaptation;
    };
  } // namespace app
} // namespace ifem
