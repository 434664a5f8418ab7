#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <ifem/app/run_options.h>
#include <ifem/app/scene_parameters.h>
#include <ifem/app/timed_run.h>

#include <iostream>

namespace ifem
{
  namespace app
  {
    /**
     * What every scene has: the parameters of the sections Scene, Time, Output, Checkpoint,
     * Failures and Verification, the options of the command line, the communicator
     * (MPI_COMM_WORLD) and an output stream that prints on rank 0; and timed(), which runs a
     * part of the scene with the wall-time TimerOutput whose summary ends a successful run.
     */
    class Scene
    {
    protected:
      Scene(const SceneParameters &scene, const RunOptions &options)
        : scene(scene)
        , options(options)
        , mpi_communicator(MPI_COMM_WORLD)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
      }

      /** Runs @p body(timer) through run_timed() (the summary only with timing output). */
      template <typename Body>
      void
      timed(const Body &body)
      {
        run_timed(mpi_communicator, pcout, options.print_timing, body);
      }

      const SceneParameters &scene;
      const RunOptions      &options;
      MPI_Comm               mpi_communicator;
      ConditionalOStream     pcout;
    };
  } // namespace app
} // namespace ifem
