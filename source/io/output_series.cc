#include <deal.II/base/utilities.h>

#include <ifem/io/output_series.h>

#include <fstream>

namespace ifem
{
  namespace io
  {
    OutputSeries::OutputSeries(const std::string &directory,
                               const std::string &name,
                               MPI_Comm           comm)
      : directory(directory.empty() || directory.back() == '/' ? directory : directory + "/")
      , name(name)
      , comm(comm)
    {
    }



    template <int dim, int spacedim>
    std::string
    OutputSeries::write(const DataOutInterface<dim, spacedim> &data_out, const double time)
    {
      const std::string pvtu =
        data_out.write_vtu_with_pvtu_record(directory, name, records.size(), comm, 4, 0);
      records.emplace_back(time, pvtu);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream pvd(directory + name + ".pvd");
          DataOutBase::write_pvd_record(pvd, records);
        }
      return pvtu;
    }



    template std::string
    OutputSeries::write(const DataOutInterface<2, 2> &, const double);
    template std::string
    OutputSeries::write(const DataOutInterface<3, 3> &, const double);
    template std::string
    OutputSeries::write(const DataOutInterface<1, 2> &, const double);
    template std::string
    OutputSeries::write(const DataOutInterface<2, 3> &, const double);
    template std::string
    OutputSeries::write(const DataOutInterface<0, 2> &, const double);
    template std::string
    OutputSeries::write(const DataOutInterface<0, 3> &, const double);
  } // namespace io
} // namespace ifem
