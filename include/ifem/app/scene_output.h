#pragma once

#include <deal.II/base/timer.h>

#include <deal.II/fe/mapping.h>

#include <deal.II/numerics/data_out.h>

#include <ifem/app/scene_parameters.h>
#include <ifem/io/checkpoint.h>
#include <ifem/io/csv_table.h>
#include <ifem/io/output_series.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  namespace app
  {
    /**
     * What a scene writes, as the sections "Output" and "Checkpoint" set it: the VTU/PVD (or
     * XDMF) series of its fields, its CSV tables, and its checkpoint with the series' states.
     * The three scenes share it, so that they write the same way: the same intervals (a
     * record every Output/Interval steps and at the last step), the same subdivisions of the
     * patches, the same file names and the same report of where the last good state is
     * when a run stops.
     */
    template <int dim>
    class SceneOutput
    {
    public:
      /**
       * @p active: whether this run writes files at all (a convergence study writes only
       * its last cycle).
       */
      SceneOutput(const SceneParameters &scene,
                  const MPI_Comm         comm,
                  TimerOutput           &timer,
                  const bool             active = true);

      /**
       * Adds the series `DIRECTORY/NAME.pvd` (or .xdmf with Output/XDMF output, unless
       * @p vtu_only: particles); returns its index. @p listed: whether the series is one of
       * the scene's fields for the messages (Output/Fields).
       */
      unsigned int
      add_series(const std::string &name,
                 const bool         vtu_only = false,
                 const bool         listed   = true);

      /** Series @p i. */
      io::OutputSeries &
      series(const unsigned int i)
      {
        return *all_series[i].series;
      }

      /** Whether a run writes a record after @p step of @p n_steps (Output/Interval). */
      bool
      output_due(const unsigned int step, const unsigned int n_steps) const
      {
        return on_interval(scene.output_interval, step, n_steps);
      }

      /** Whether a run prints a progress line after @p step (Output/Progress interval). */
      bool
      progress_due(const unsigned int step, const unsigned int n_steps) const
      {
        return on_interval(scene.progress_interval, step, n_steps);
      }

      /** Whether a run writes its checkpoint after @p step (Checkpoint/Interval). */
      bool
      checkpoint_due(const unsigned int step, const unsigned int n_steps) const
      {
        return on_interval(scene.checkpoint_interval, step, n_steps);
      }

      /** Whether the scene writes VTU records at all (Output/Interval > 0, and active). */
      bool
      writes_records() const
      {
        return active && scene.output_interval > 0;
      }

      /**
       * Builds the patches of @p data_out (its DoFHandler and fields attached) with
       * @p mapping, Output/Subdivisions (or @p degree when 0) and curved inner cells, and
       * writes them as the record of time @p t of series @p i. Nothing if !writes_records().
       */
      void
      write(const unsigned int  i,
            DataOut<dim>       &data_out,
            const Mapping<dim> &mapping,
            const unsigned int  degree,
            const double        t);

      /**
       * A CSV table `DIRECTORY/FILE` with @p columns, written by rank 0 when the scene is
       * active and @p enabled; after a restart at @p resume_after its earlier rows are kept.
       */
      std::unique_ptr<io::CSVTable>
      make_table(const std::string              &file,
                 const std::vector<std::string> &columns,
                 const bool                      enabled = true,
                 const double resume_after = std::numeric_limits<double>::quiet_NaN()) const;

      /** `DIRECTORY/checkpoint.bin` */
      std::string
      checkpoint_file() const;

      /**
       * Writes @p data (the solver's state) as the checkpoint of @p step, with the scene's
       * @p signature (what a restart must agree with) and the states of the series.
       */
      void
      write_checkpoint(io::CheckpointData        &data,
                       const std::vector<double> &signature,
                       const unsigned int         step);

      /**
       * Reads the checkpoint, checks that it was written by a scene with this @p signature
       * (InputError naming Checkpoint/Resume otherwise, with @p describe of both), restores
       * the series and returns the data; @p step is the step it was written after.
       */
      io::CheckpointData
      read_checkpoint(const std::vector<double>                                     &signature,
                      const std::function<std::string(const std::vector<double> &)> &describe,
                      unsigned int                                                  &step,
                      const std::vector<unsigned int> &free_entries = {});

      /** The listed series' files, each prefixed by @p prefix and a space before it. */
      std::string
      series_files(const std::string &prefix) const;

      /** The largest number of records of a series. */
      unsigned int
      max_records() const;

      /** The output directory. */
      const std::string &
      directory() const
      {
        return scene.output_directory;
      }

    private:
      static bool
      on_interval(const unsigned int interval,
                  const unsigned int step,
                  const unsigned int n_steps)
      {
        return interval && (step % interval == 0 || step == n_steps);
      }

      struct Series
      {
        std::string                       name;
        std::string                       file; ///< name.pvd or name.xdmf
        bool                              listed;
        std::unique_ptr<io::OutputSeries> series;
      };

      const SceneParameters &scene;
      const MPI_Comm         comm;
      TimerOutput           &timer;
      const bool             active;
      std::vector<Series>    all_series;
    };
  } // namespace app
} // namespace ifem
