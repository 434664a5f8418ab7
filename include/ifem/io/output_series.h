#pragma once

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
     * animation even while a run goes on.
     */
    class OutputSeries
    {
    public:
      OutputSeries(const std::string &directory, const std::string &name, MPI_Comm comm);

      /**
       * Writes the patches of @p data_out (already built: a DataOut of the fluid or the
       * solid, or a Particles::DataOut) for @p time.
       */
      template <int dim, int spacedim = dim>
      std::string
      write(const DataOutInterface<dim, spacedim> &data_out, const double time);

      /** The records written so far: (time, PVTU file name). */
      const std::vector<std::pair<double, std::string>> &
      get_records() const
      {
        return records;
      }

      /**
       * Continues the series of an earlier run (a restart): @p earlier are its records; the
       * next write() numbers its files after them and the PVD lists all of them.
       */
      void
      restore(const std::vector<std::pair<double, std::string>> &earlier)
      {
        records = earlier;
      }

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
      std::vector<std::pair<double, std::string>> records;
    };
  } // namespace io
} // namespace ifem
