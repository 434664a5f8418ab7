#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ifem/base/step_agreement.h>

#include <set>
#include <string>

namespace ifem
{
  using namespace dealii;
  namespace app
  {

    /**
     * What a scene is and how it runs, in the subsections "Scene", "Time", "Output",
     * "Checkpoint", "Failures" and "Verification": its dimension and kind (which modules it
     * builds), the time interval and step, what it writes where, and what a failed step does.
     * The physics of each module has its own subsections.
     */
    struct SceneParameters
    {
      /** Declares the entries of its subsections, each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      /** After parsing: refuses what the patterns cannot see, naming the entry. */
      void
      check() const;

      unsigned int dimension = 2;
      std::string  kind      = "fluid";

      double start_time = 0;
      double end_time   = 1;
      double time_step  = 1e-2;

      std::string           output_directory  = "output";
      std::string           output_name       = "fluid";
      unsigned int          output_interval   = 10; ///< steps between VTU outputs; 0: none
      unsigned int          progress_interval = 10;
      unsigned int          subdivisions = 0; ///< of each cell in the VTU output; 0: the degree
      std::set<std::string> output_fields = {"fluid", "solid", "particles"}; ///< IFEM scenes
      bool                  xdmf_output = false; ///< XDMF + HDF5 instead of VTU (not particles)

      unsigned int checkpoint_interval = 0;     ///< steps between checkpoints; 0: none
      bool         resume              = false; ///< from `OUTPUT_DIRECTORY/checkpoint.bin`
      /** Resume with Time/Time step even if the checkpoint was written with another. */
      bool another_time_step = false;
      /** Expressions separated by '|': the fixed fluid mesh refined after a resume. */
      std::string refine_on_resume;
      /** Checkpoint/Refine solid on resume: global solid refinements the checkpoint lacks. */
      unsigned int refine_solid_on_resume = 0;

      double agreement_timeout = 60; ///< seconds a failed rank waits for the others
      StepAgreement::FaultInjection fault_injection; ///< for tests of the failure path

      std::string  exact_solution;             ///< dim+1 expressions, empty: none
      unsigned int convergence_cycles = 1;     ///< runs on successively refined meshes
      bool         halve_time_step    = false; ///< and with dt halved each cycle
      bool         refine_mesh        = true;  ///< and with the mesh refined each cycle
    };
  } // namespace app
} // namespace ifem
