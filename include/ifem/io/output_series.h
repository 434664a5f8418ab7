#pragma once

#include <deal.II/base/data_out_base.h>

#include <deal.II/base/mpi.h>

#include <deal.II/numerics/data_out.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace io
  {
    /**
     * A time series of one kind of output (the fluid, the solid, the particles): every call
     * of write() writes one VTU file per rank and a PVTU record, and rewrites the PVD file
     * that lists all of them with their times, so that ParaView opens `<name>.pvd` as an
     * animation even while a run goes on. For large runs the format may be XDMF + HDF5
     * instead: one `<name>_NNNN.h5` per write (one file, written by all ranks) and
     * `<name>.xdmf` listing them (ParaView and VisIt open it).
     */
    class OutputSeries
    {
    public:
      /** The file format of a series. */
      enum class Format
      {
        vtu, ///< one VTU per rank, a PVTU record per write, a PVD file listing them
        xdmf ///< one HDF5 file per write (written in parallel), an XDMF file listing them
      };

      OutputSeries(const std::string &directory,
                   const std::string &name,
                   MPI_Comm           comm,
                   const Format       format = Format::vtu);

      /**
       * Writes the patches of @p data_out (already built: a DataOut of the fluid or the
       * solid, or a Particles::DataOut) for @p time.
       */
      template <int dim, int spacedim = dim>
      std::string
      write(DataOutInterface<dim, spacedim> &data_out, const double time);

      /** What the series has written so far, as a string for a checkpoint. */
      std::string
      save_state() const;

      /**
       * Continues the series of an earlier run (a restart) from its save_state(): the next
       * write() numbers its files after the earlier ones and the PVD/XDMF file lists all.
       */
      void
      restore_state(const std::string &state);

      /** The number of records written. */
      unsigned int
      size() const
      {
        return records.size();
      }

    private:
      std::string                                 directory;
      std::string                                 name;
      MPI_Comm                                    comm;
      Format                                      format;
      std::vector<std::pair<double, std::string>> records;
      std::vector<XDMFEntry>                      xdmf_entries;
    };
  } // namespace io
} // namespace ifem
