#include <ifem/base/input_error.h>
#include <ifem/app/scene_parameters.h>

#include <deal.II/base/utilities.h>

namespace ifem
{
  namespace app
  {
    void
    SceneParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      {
        prm.declare_entry("Dimension",
                          "2",
                          Patterns::Integer(2, 3),
                          "Space dimension, 2 or 3.");
        prm.declare_entry("Kind",
                          "fluid",
                          Patterns::Selection("fluid|solid|ifem"),
                          "What the scene builds and solves. fluid: Navier-Stokes alone on "
                          "the Fluid grid; solid: the Lagrangian solid alone on the Solid grid "
                          "(static or dynamic, for verification); ifem: the solid immersed in "
                          "the fluid, coupled by the kernel of 'Coupling' (the paper's IFEM).");
      }
      prm.leave_subsection();

      prm.enter_subsection("Time");
      {
        prm.declare_entry("Start time", "0", Patterns::Double(), "Time of the initial state.");
        prm.declare_entry("End time", "1", Patterns::Double(), "The run stops at this time.");
        prm.declare_entry("Time step", "0.01", Patterns::Double(0), "Constant time step dt.");
      }
      prm.leave_subsection();

      prm.enter_subsection("Output");
      {
        prm.declare_entry("Directory",
                          "output",
                          Patterns::Anything(),
                          "Where the VTU/PVD files, the CSV time series and the parameters "
                          "used are written; created if missing.");
        prm.declare_entry("Name",
                          "fluid",
                          Patterns::Anything(),
                          "Base name of the fluid files.");
        prm.declare_entry("Interval",
                          "10",
                          Patterns::Integer(0),
                          "Time steps between VTU outputs (the initial and final states are "
                          "always written); 0: no VTU output at all.");
        prm.declare_entry("Progress interval",
                          "10",
                          Patterns::Integer(0),
                          "Time steps between progress lines; 0: none.");
        prm.declare_entry("Fields",
                          "fluid, solid, particles",
                          Patterns::MultipleSelection("fluid|solid|particles"),
                          "IFEM scenes: which VTU series to write at each output step (fluid: "
                          "velocity, pressure, vorticity; solid: the deformed solid with its "
                          "stresses; particles: the solid points with velocity and force). A "
                          "field that is not written is not computed.");
        prm.declare_entry(
          "Format",
          "vtu",
          Patterns::Selection("vtu|xdmf"),
          "vtu: one VTU file per rank and write, with PVTU records and a PVD "
          "time series (<name>.pvd); xdmf: one HDF5 file per write, written by "
          "all ranks together, and an XDMF time series (<name>.xdmf), better for "
          "large runs. Particles are always VTU.");
        prm.declare_entry("Subdivisions",
                          "0",
                          Patterns::Integer(0, 8),
                          "Subdivisions of each cell in the VTU output; 0: the velocity "
                          "degree (so that curved Q2 fields look right).");
      }
      prm.leave_subsection();

      prm.enter_subsection("Checkpoint");
      {
        prm.declare_entry("Interval",
                          "0",
                          Patterns::Integer(0),
                          "IFEM scenes: time steps between checkpoints (and one at the end); "
                          "0: none. The checkpoint is <Output/Directory>/checkpoint.bin; it is "
                          "written to checkpoint.bin.new first and then renamed, so that a "
                          "crash while writing leaves the previous one intact.");
        prm.declare_entry(
          "Resume",
          "false",
          Patterns::Bool(),
          "IFEM scenes: continue from <Output/Directory>/checkpoint.bin (same "
          "scene, same meshes, same number of MPI ranks) to Time/End time; the "
          "CSV and PVD series of the earlier run are continued, and the numbers "
          "are those of an uninterrupted run.");
      }
      prm.leave_subsection();

      prm.enter_subsection("Failures");
      {
        prm.declare_entry("Agreement timeout",
                          "60",
                          Patterns::Double(0),
                          "Seconds a rank whose time step failed (a solver error, a deal.II "
                          "assertion, bad numbers) waits for the other ranks to finish that "
                          "step. If they all come, the step is undone on every rank, the last "
                          "good state written and the run ends with status 2; if not (they "
                          "wait in a collective call that the failed rank left), the failed "
                          "rank prints its message and ends all ranks with MPI_Abort (status "
                          "2). Longer than the longest step's wall time.");
        prm.declare_entry("Inject failure at step",
                          "0",
                          Patterns::Integer(0),
                          "For testing the failure path: the time step (counted from 1 in "
                          "this run) in which a deal.II exception is thrown; 0: none.");
        prm.declare_entry("Inject failure where",
                          "end",
                          Patterns::Selection("start|end"),
                          "start: before the step's work, so that ranks without the failure "
                          "wait in the step's first collective call; end: after the step's "
                          "work (the undo is then seen in the output).");
        prm.declare_entry("Inject failure on ranks",
                          "all",
                          Patterns::Anything(),
                          "all, or a comma-separated list of MPI ranks that fail.");
      }
      prm.leave_subsection();

      prm.enter_subsection("Verification");
      {
        prm.declare_entry("Exact solution",
                          "",
                          Patterns::Anything(),
                          "Exact velocity and pressure (dim+1 expressions of x, y, z, t, "
                          "separated by ';', constants from 'Fluid boundary conditions/"
                          "Constants'); when given, the final errors are printed.");
        prm.declare_entry("Convergence cycles",
                          "1",
                          Patterns::Integer(1, 8),
                          "Run the scene this many times, refining the mesh globally once "
                          "more each time, and print the errors with their rates.");
        prm.declare_entry("Refine mesh each cycle",
                          "true",
                          Patterns::Bool(),
                          "In a convergence study, refine the mesh once more each cycle; false "
                          "with a halved time step isolates the temporal error.");
        prm.declare_entry("Halve time step each cycle",
                          "false",
                          Patterns::Bool(),
                          "In a convergence study, also halve the time step each cycle (for "
                          "the temporal order of a time scheme).");
      }
      prm.leave_subsection();
    }



    void
    SceneParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      dimension = prm.get_integer("Dimension");
      kind      = prm.get("Kind");
      prm.leave_subsection();

      prm.enter_subsection("Time");
      start_time = prm.get_double("Start time");
      end_time   = prm.get_double("End time");
      time_step  = prm.get_double("Time step");
      IFEM_CHECK_INPUT(time_step > 0, "Time/Time step: must be positive");
      IFEM_CHECK_INPUT(end_time >= start_time,
                       "Time/End time: must not be before Time/Start time");
      prm.leave_subsection();

      prm.enter_subsection("Output");
      output_directory  = prm.get("Directory");
      output_name       = prm.get("Name");
      output_interval   = prm.get_integer("Interval");
      progress_interval = prm.get_integer("Progress interval");
      subdivisions      = prm.get_integer("Subdivisions");
      xdmf_output       = prm.get("Format") == "xdmf";
      output_fields.clear();
      for (const auto &f : Utilities::split_string_list(prm.get("Fields")))
        output_fields.insert(f);
      prm.leave_subsection();

      prm.enter_subsection("Checkpoint");
      checkpoint_interval = prm.get_integer("Interval");
      resume              = prm.get_bool("Resume");
      prm.leave_subsection();
      IFEM_CHECK_INPUT(kind == "ifem" || (checkpoint_interval == 0 && !resume),
                       "Checkpoint: only IFEM scenes (Scene/Kind = ifem) write and resume "
                       "checkpoints");

      prm.enter_subsection("Failures");
      agreement_timeout        = prm.get_double("Agreement timeout");
      fault_injection.step     = prm.get_integer("Inject failure at step");
      fault_injection.at_start = prm.get("Inject failure where") == "start";
      fault_injection.ranks.clear();
      if (prm.get("Inject failure on ranks") != "all")
        for (const auto &r : Utilities::split_string_list(prm.get("Inject failure on ranks")))
          {
            IFEM_CHECK_INPUT(!r.empty() &&
                               r.find_first_not_of("0123456789") == std::string::npos,
                             "Failures/Inject failure on ranks: '" + r +
                               "' is not a rank number (give 'all' or a list such as 1, 3)");
            fault_injection.ranks.push_back(std::stoul(r));
          }
      prm.leave_subsection();

      prm.enter_subsection("Verification");
      exact_solution     = prm.get("Exact solution");
      convergence_cycles = prm.get_integer("Convergence cycles");
      halve_time_step    = prm.get_bool("Halve time step each cycle");
      refine_mesh        = prm.get_bool("Refine mesh each cycle");
      IFEM_CHECK_INPUT(
        refine_mesh || halve_time_step || convergence_cycles == 1,
        "Verification: a convergence study must refine the mesh or the time step");
      prm.leave_subsection();
    }
  } // namespace app
} // namespace ifem
