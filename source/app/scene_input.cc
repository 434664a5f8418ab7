#include <ifem/app/scene_input.h>

namespace ifem
{
  namespace app
  {
    SceneInput::SceneInput()
      : fluid_grid("Fluid grid", "hyper_cube", "0 : 1 : true", 3)
      , solid_grid("Solid grid",
                   "subdivided_hyper_rectangle",
                   "8, 2 : 0, 0 : 1, 0.25 : true",
                   0)
    {
    }



    void
    SceneInput::add_parameters(ParameterHandler &prm)
    {
      scene.add_parameters(prm);
      fluid_grid.add_parameters(prm);
      fluid.add_parameters(prm);
      boundary_conditions.add_parameters(prm);
      flow_functionals.add_parameters(prm);
      solid_grid.add_parameters(prm);
      material.add_parameters(prm);
      solid.add_parameters(prm);
      coupling.add_parameters(prm);
      ifem.add_parameters(prm);
      mesh_adaptation.add_parameters(prm);
    }



    void
    SceneInput::check_modules()
    {
      if (scene.kind != "solid")
        fluid.check();
      if (scene.kind != "fluid")
        {
          material.check();
          solid.check(scene.dimension);
        }
      if (scene.kind == "ifem")
        mesh_adaptation.check();
    }
  } // namespace app
} // namespace ifem
