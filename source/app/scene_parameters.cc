#include <ifem/base/bound_parameters.h>
#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>
#include <ifem/app/scene_parameters.h>

#include <deal.II/base/utilities.h>

namespace ifem
{
  namespace app
  {
    namespace
    {
      const NamedValues<bool> output_formats   = {{"vtu", false}, {"xdmf", true}};
      const NamedValues<bool> injection_places = {{"start", true}, {"end", false}};

      /** "all" for no ranks (every rank fails), else the ranks separated by ", ". */
      std::string
      rank_list(const std::vector<unsigned int> &ranks)
      {
        std::string text;
        for (const auto r : ranks)
          text += (text.empty() ? "" : ", ") + std::to_string(r);
        return ranks.empty() ? "all" : text;
      }

      std::vector<unsigned int>
      parse_rank_list(const std::string &text)
      {
        std::vector<unsigned int> ranks;
        if (text != "all")
          for (const auto &r : Utilities::split_string_list(text))
            {
              IFEM_CHECK_INPUT(!r.empty() &&
                                 r.find_first_not_of("0123456789") == std::string::npos,
                               "Failures/Inject failure on ranks: '" + r +
                                 "' is not a rank number (give 'all' or a list such as 1, 3)");
              ranks.push_back(std::stoul(r));
            }
        return ranks;
      }

      /** An entry of "all" or ranks, bound to @p ranks (empty: all). */
      void
      add_rank_list(ParameterHandler          &prm,
                    const std::string         &entry,
                    std::vector<unsigned int> &ranks,
                    const std::string         &documentation)
      {
        prm.declare_entry(entry, rank_list(ranks), Patterns::Anything(), documentation);
        prm.add_action(entry,
                       [&ranks](const std::string &text) { ranks = parse_rank_list(text); });
      }
    } // namespace



    void
    SceneParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      {
        prm.add_parameter("Dimension",
                          dimension,
                          "Space dimension, 2 or 3.",
                          Patterns::Integer(2, 3));
        prm.add_parameter("Kind",
                          kind,
                          "What the scene builds and solves. fluid: Navier-Stokes alone on "
                          "the Fluid grid; solid: the Lagrangian solid alone on the Solid grid "
                          "(static or dynamic, for verification); ifem: the solid immersed in "
                          "the fluid, coupled by the kernel of 'Coupling' (the paper's IFEM).",
                          Patterns::Selection("fluid|solid|ifem"));
      }
      prm.leave_subsection();

      prm.enter_subsection("Time");
      {
        prm.add_parameter("Start time",
                          start_time,
                          "Time of the initial state.",
                          Patterns::Double());
        prm.add_parameter("End time",
                          end_time,
                          "The run stops at this time.",
                          Patterns::Double());
        prm.add_parameter("Time step",
                          time_step,
                          "Constant time step dt.",
                          Patterns::Double(0));
      }
      prm.leave_subsection();

      prm.enter_subsection("Output");
      {
        prm.add_parameter("Directory",
                          output_directory,
                          "Where the VTU/PVD files, the CSV time series and the parameters "
                          "used are written; created if missing.");
        prm.add_parameter("Name", output_name, "Base name of the fluid files.");
        prm.add_parameter("Interval",
                          output_interval,
                          "Time steps between VTU outputs (the initial and final states are "
                          "always written); 0: no VTU output at all.",
                          Patterns::Integer(0));
        prm.add_parameter("Progress interval",
                          progress_interval,
                          "Time steps between progress lines; 0: none.",
                          Patterns::Integer(0));
        bound_parameters::add_choices(
          prm,
          "Fields",
          output_fields,
          "fluid|solid|particles",
          "IFEM scenes: which VTU series to write at each output step (fluid: "
          "velocity, pressure, vorticity; solid: the deformed solid with its "
          "stresses; particles: the solid points with velocity and force). A "
          "field that is not written is not computed.");
        output_formats.add_parameter(
          prm,
          "Format",
          xdmf_output,
          "vtu: one VTU file per rank and write, with PVTU records and a PVD "
          "time series (<name>.pvd); xdmf: one HDF5 file per write, written by "
          "all ranks together, and an XDMF time series (<name>.xdmf), better for "
          "large runs. Particles are always VTU.");
        prm.add_parameter("Subdivisions",
                          subdivisions,
                          "Subdivisions of each cell in the VTU output; 0: the velocity "
                          "degree (so that curved Q2 fields look right).",
                          Patterns::Integer(0, 8));
      }
      prm.leave_subsection();

      prm.enter_subsection("Checkpoint");
      {
        prm.add_parameter("Interval",
                          checkpoint_interval,
                          "IFEM scenes: time steps between checkpoints (and one at the end); "
                          "0: none. The checkpoint is <Output/Directory>/checkpoint.bin; it is "
                          "written to checkpoint.bin.new first and then renamed, so that a "
                          "crash while writing leaves the previous one intact.",
                          Patterns::Integer(0));
        prm.add_parameter(
          "Resume",
          resume,
          "IFEM scenes: continue from <Output/Directory>/checkpoint.bin (same "
          "scene, same meshes, same number of MPI ranks) to Time/End time; the "
          "CSV and PVD series of the earlier run are continued, and the numbers "
          "are those of an uninterrupted run.");
        prm.add_parameter(
          "Allow another time step",
          another_time_step,
          "IFEM scenes with Resume: continue with Time/Time step although the checkpoint "
          "was written with another one (otherwise refused). The fluid's BDF2 takes its "
          "variable-step coefficients in the first step (and its extrapolation of the "
          "convection), the solid's update is a one-step scheme; the steps are counted on "
          "from the checkpoint's. For a convergence study in dt from a developed state.");
        prm.add_parameter(
          "Refine fluid on resume",
          refine_on_resume,
          "IFEM scenes with Resume and a fixed fluid grid (no Mesh adaptation): after "
          "reading the checkpoint, refine the fluid grid once per expression, in turn, "
          "where an expression of the cell centre (x, y, z) is positive (as Fluid "
          "grid/Local refinement, several separated by '|'), the fluid's state "
          "interpolated onto the finer grid (exact where the cells are straight-sided: the "
          "finer space contains the coarser one; a curved cell's children follow its "
          "manifold). "
          "It starts a finer run from a coarser one's developed state. The coordinates "
          "are those of the grid as made (after its vertex transformation); without a "
          "vertex transformation, the checkpoints of the refined run resume with these "
          "expressions appended to Fluid grid/Local refinement and this left empty. "
          "Empty: none.",
          Patterns::Anything());
        prm.add_parameter(
          "Refine solid on resume",
          refine_solid_on_resume,
          "IFEM scenes with Resume: the checkpoint was written with this many fewer global "
          "refinements of the solid (Solid grid/Initial global refinements minus this); "
          "its solid state is interpolated onto this scene's finer solid: the "
          "displacement and the velocities exactly where the solid's cells are "
          "straight-sided and made without a nonlinear vertex transformation (the finer "
          "space contains the coarser one), the nodal force as "
          "a density per lumped mass (its sum kept). For a convergence study in the solid's "
          "level from a developed state; the checkpoints of the refined run resume with "
          "this 0. Not with Solid grid/Local refinement. 0: the checkpoint's solid is this "
          "scene's.",
          Patterns::Integer(0, 8));
      }
      prm.leave_subsection();

      prm.enter_subsection("Failures");
      {
        prm.add_parameter("Agreement timeout",
                          agreement_timeout,
                          "Seconds a rank whose time step failed (a solver error, a deal.II "
                          "assertion, bad numbers) waits for the other ranks to finish that "
                          "step. If they all come, the step is undone on every rank, the last "
                          "good state written and the run ends with status 2; if not (they "
                          "wait in a collective call that the failed rank left), the failed "
                          "rank prints its message and ends all ranks with MPI_Abort (status "
                          "2). Longer than the longest step's wall time.",
                          Patterns::Double(0));
        prm.add_parameter("Inject failure at step",
                          fault_injection.step,
                          "For testing the failure path: the time step (counted from 1 in "
                          "this run) in which a deal.II exception is thrown; 0: none.",
                          Patterns::Integer(0));
        injection_places.add_parameter(
          prm,
          "Inject failure where",
          fault_injection.at_start,
          "start: before the step's work, so that ranks without the failure "
          "wait in the step's first collective call; end: after the step's "
          "work (the undo is then seen in the output).");
        add_rank_list(prm,
                      "Inject failure on ranks",
                      fault_injection.ranks,
                      "all, or a comma-separated list of MPI ranks that fail.");
      }
      prm.leave_subsection();

      prm.enter_subsection("Verification");
      {
        prm.add_parameter("Exact solution",
                          exact_solution,
                          "Exact velocity and pressure (dim+1 expressions of x, y, z, t, "
                          "separated by ';', constants from 'Fluid boundary conditions/"
                          "Constants'); when given, the final errors are printed.");
        prm.add_parameter("Convergence cycles",
                          convergence_cycles,
                          "Run the scene this many times, refining the mesh globally once "
                          "more each time, and print the errors with their rates.",
                          Patterns::Integer(1, 8));
        prm.add_parameter("Refine mesh each cycle",
                          refine_mesh,
                          "In a convergence study, refine the mesh once more each cycle; false "
                          "with a halved time step isolates the temporal error.");
        prm.add_parameter("Halve time step each cycle",
                          halve_time_step,
                          "In a convergence study, also halve the time step each cycle (for "
                          "the temporal order of a time scheme).");
      }
      prm.leave_subsection();
    }



    void
    SceneParameters::check() const
    {
      IFEM_CHECK_INPUT(time_step > 0, "Time/Time step: must be positive");
      IFEM_CHECK_INPUT(end_time >= start_time,
                       "Time/End time: must not be before Time/Start time");
      IFEM_CHECK_INPUT(kind == "ifem" || (checkpoint_interval == 0 && !resume),
                       "Checkpoint: only IFEM scenes (Scene/Kind = ifem) write and resume "
                       "checkpoints");
      IFEM_CHECK_INPUT(!another_time_step || resume,
                       "Checkpoint/Allow another time step: needs Checkpoint/Resume = true");
      IFEM_CHECK_INPUT(refine_on_resume.empty() || resume,
                       "Checkpoint/Refine fluid on resume: needs Checkpoint/Resume = true");
      IFEM_CHECK_INPUT(refine_solid_on_resume == 0 || resume,
                       "Checkpoint/Refine solid on resume: needs Checkpoint/Resume = true");
      IFEM_CHECK_INPUT(
        refine_mesh || halve_time_step || convergence_cycles == 1,
        "Verification: a convergence study must refine the mesh or the time step");
    }
  } // namespace app
} // namespace ifem
