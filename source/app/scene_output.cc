#include <deal.II/base/mpi.h>

#include <ifem/app/scene_output.h>
#include <ifem/base/input_error.h>

#include <algorithm>

namespace ifem
{
  namespace app
  {
    template <int dim>
    SceneOutput<dim>::SceneOutput(const SceneParameters &scene,
                                  const MPI_Comm         comm,
                                  TimerOutput           &timer,
                                  const bool             active)
      : scene(scene)
      , comm(comm)
      , timer(timer)
      , active(active)
    {
    }



    template <int dim>
    unsigned int
    SceneOutput<dim>::add_series(const std::string &name,
                                 const bool         vtu_only,
                                 const bool         listed)
    {
      const bool xdmf = scene.xdmf_output && !vtu_only;
      all_series.push_back(
        {name,
         name + (xdmf ? ".xdmf" : ".pvd"),
         listed,
         std::make_unique<io::OutputSeries>(scene.output_directory,
                                            name,
                                            comm,
                                            xdmf ? io::OutputSeries::Format::xdmf :
                                                   io::OutputSeries::Format::vtu)});
      return all_series.size() - 1;
    }



    template <int dim>
    void
    SceneOutput<dim>::write(const unsigned int  i,
                            DataOut<dim>       &data_out,
                            const Mapping<dim> &mapping,
                            const unsigned int  degree,
                            const double        t)
    {
      if (!writes_records())
        return;
      TimerOutput::Scope scope(timer, "output: VTU");
      data_out.build_patches(mapping,
                             scene.subdivisions ? scene.subdivisions : degree,
                             DataOut<dim>::curved_inner_cells);
      all_series[i].series->write(data_out, t);
    }



    template <int dim>
    std::unique_ptr<io::CSVTable>
    SceneOutput<dim>::make_table(const std::string              &file,
                                 const std::vector<std::string> &columns,
                                 const bool                      enabled,
                                 const double                    resume_after) const
    {
      const bool is_root = Utilities::MPI::this_mpi_process(comm) == 0;
      return std::make_unique<io::CSVTable>(scene.output_directory + "/" + file,
                                            columns,
                                            active && enabled && is_root,
                                            resume_after);
    }



    template <int dim>
    std::string
    SceneOutput<dim>::checkpoint_file() const
    {
      return scene.output_directory + "/checkpoint.bin";
    }



    template <int dim>
    void
    SceneOutput<dim>::write_checkpoint(io::CheckpointData        &data,
                                       const std::vector<double> &signature,
                                       const unsigned int         step)
    {
      TimerOutput::Scope scope(timer, "output: checkpoint");
      data.arrays["scene/signature"] = signature;
      data.arrays["scene/step"]      = {double(step)};
      for (const auto &s : all_series)
        data.texts["series/" + s.name] = s.series->save_state();
      data.write(checkpoint_file(), comm);
    }



    template <int dim>
    io::CheckpointData
    SceneOutput<dim>::read_checkpoint(
      const std::vector<double>                                     &signature,
      const std::function<std::string(const std::vector<double> &)> &describe,
      unsigned int                                                  &step,
      const std::vector<unsigned int>                               &free_entries)
    {
      const std::string  file = checkpoint_file();
      io::CheckpointData data = io::CheckpointData::read(file, comm);
      const auto        &then = data.array("scene/signature");
      auto               now  = signature;
      for (const auto i : free_entries)
        if (i < now.size() && i < then.size())
          now[i] = then[i];
      IFEM_CHECK_INPUT(then == now,
                       "Checkpoint/Resume: " + file + " was written by another scene (" +
                         describe(then) + "; this one: " + describe(signature) +
                         "): resume with the same scene, meshes, time step (or "
                         "Checkpoint/Allow another time step = true) and number of ranks");
      step = static_cast<unsigned int>(data.array("scene/step")[0]);
      for (auto &s : all_series)
        {
          const auto it = data.texts.find("series/" + s.name);
          IFEM_CHECK_INPUT(it != data.texts.end(),
                           "Checkpoint/Resume: the checkpoint has no output series '" + s.name +
                             "'");
          s.series->restore_state(it->second);
        }
      return data;
    }



    template <int dim>
    std::string
    SceneOutput<dim>::series_files(const std::string &prefix) const
    {
      std::string list;
      for (const auto &s : all_series)
        if (s.listed)
          list += " " + prefix + s.file;
      return list;
    }



    template <int dim>
    unsigned int
    SceneOutput<dim>::max_records() const
    {
      unsigned int n = 0;
      for (const auto &s : all_series)
        n = std::max(n, s.series->size());
      return n;
    }



    template class SceneOutput<2>;
    template class SceneOutput<3>;
  } // namespace app
} // namespace ifem
