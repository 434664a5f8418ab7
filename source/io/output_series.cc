#include <deal.II/base/utilities.h>

#include <ifem/io/output_series.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <fstream>
#include <sstream>

namespace ifem
{
  namespace io
  {
    OutputSeries::OutputSeries(const std::string &directory,
                               const std::string &name,
                               MPI_Comm           comm,
                               const Format       format)
      : directory(directory.empty() || directory.back() == '/' ? directory : directory + "/")
      , name(name)
      , comm(comm)
      , format(format)
    {
    }



    std::string
    OutputSeries::save_state() const
    {
      std::ostringstream              out;
      boost::archive::binary_oarchive archive(out);
      archive << records << xdmf_entries;
      return out.str();
    }



    void
    OutputSeries::restore_state(const std::string &state)
    {
      std::istringstream              in(state);
      boost::archive::binary_iarchive archive(in);
      archive >> records >> xdmf_entries;
    }



    template <int dim, int spacedim>
    std::string
    OutputSeries::write(DataOutInterface<dim, spacedim> &data_out, const double time)
    {
      if (format == Format::xdmf)
        {
          const std::string h5 =
            name + "_" + Utilities::int_to_string(records.size(), 4) + ".h5";
          DataOutBase::DataOutFilter filter(DataOutBase::DataOutFilterFlags(true, true));
          data_out.write_filtered_data(filter);
          data_out.write_hdf5_parallel(filter, directory + h5, comm);
          xdmf_entries.push_back(data_out.create_xdmf_entry(filter, h5, time, comm));
          data_out.write_xdmf_file(xdmf_entries, directory + name + ".xdmf", comm);
          records.emplace_back(time, h5);
          return h5;
        }
      // zlib's fastest level: on the paper's falling disk with 12160 coupling points the
      // default (best_compression) spent about 8 % of the run compressing, for files 2 %
      // smaller (doc/ifem.md, "Mesh adaptation")
      DataOutBase::VtkFlags flags;
      flags.compression_level = DataOutBase::VtkFlags::best_speed;
      data_out.set_flags(flags);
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
    OutputSeries::write(DataOutInterface<2, 2> &, const double);
    template std::string
    OutputSeries::write(DataOutInterface<3, 3> &, const double);
    template std::string
    OutputSeries::write(DataOutInterface<1, 2> &, const double);
    template std::string
    OutputSeries::write(DataOutInterface<2, 3> &, const double);
    template std::string
    OutputSeries::write(DataOutInterface<0, 2> &, const double);
    template std::string
    OutputSeries::write(DataOutInterface<0, 3> &, const double);
  } // namespace io
} // namespace ifem
