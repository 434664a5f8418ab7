#include <deal.II/base/mpi.h>

#include <ifem/base/collective.h>
#include <ifem/base/input_error.h>
#include <ifem/io/checkpoint.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <filesystem>
#include <fstream>

namespace ifem
{
  namespace io
  {
    namespace
    {
      const std::string magic = "ifem checkpoint 1";
    }



    const std::vector<double> &
    CheckpointData::array(const std::string &key) const
    {
      const auto it = arrays.find(key);
      IFEM_CHECK_INPUT(it != arrays.end(),
                       "Checkpoint/Resume: the checkpoint has no entry '" + key +
                         "' (written by another kind of scene or version?)");
      return it->second;
    }



    void
    CheckpointData::write(const std::string &filename, const MPI_Comm comm) const
    {
      std::string error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          const std::string partial = filename + ".new";
          {
            std::ofstream out(partial, std::ios::binary);
            if (out.good())
              {
                boost::archive::binary_oarchive archive(out);
                archive << magic << arrays << texts;
              }
            out.close();
            if (!out.good())
              error = "cannot write the checkpoint '" + partial + "'";
          }
          if (error.empty())
            {
              std::error_code code;
              std::filesystem::rename(partial, filename, code);
              if (code)
                error = "cannot rename '" + partial + "' to '" + filename +
                        "': " + code.message();
            }
        }
      error = Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw RunAborted(error);
    }



    CheckpointData
    CheckpointData::read(const std::string &filename, const MPI_Comm comm)
    {
      CheckpointData data;
      std::string    error;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ifstream in(filename, std::ios::binary);
          if (!in.good())
            error = "Checkpoint/Resume: cannot open the checkpoint '" + filename + "'";
          else
            try
              {
                boost::archive::binary_iarchive archive(in);
                std::string                     header;
                archive >> header;
                if (header != magic)
                  error = "Checkpoint/Resume: '" + filename + "' is not an ifem checkpoint";
                else
                  archive >> data.arrays >> data.texts;
              }
            catch (const std::exception &e)
              {
                error = "Checkpoint/Resume: cannot read '" + filename + "': " + e.what();
              }
        }
      error = Utilities::MPI::broadcast(comm, error, 0);
      IFEM_CHECK_INPUT(error.empty(), error);
      data.arrays = Utilities::MPI::broadcast(comm, data.arrays, 0);
      data.texts  = Utilities::MPI::broadcast(comm, data.texts, 0);
      return data;
    }



    std::vector<double>
    gather(const TrilinosWrappers::MPI::Vector &vector)
    {
      Vector<double> values(vector.size());
      for (const auto i : vector.locally_owned_elements())
        values[i] = vector[i];
      sum_over_ranks(values, vector.get_mpi_communicator());
      return to_std(values);
    }



    void
    scatter(const std::vector<double> &values, TrilinosWrappers::MPI::Vector &vector)
    {
      AssertDimension(values.size(), vector.size());
      TrilinosWrappers::MPI::Vector owned(vector.locally_owned_elements(),
                                          vector.get_mpi_communicator());
      for (const auto i : owned.locally_owned_elements())
        owned[i] = values[i];
      owned.compress(VectorOperation::insert);
      vector = owned;
    }



    std::vector<double>
    to_std(const Vector<double> &v)
    {
      return std::vector<double>(v.begin(), v.end());
    }



    Vector<double>
    from_std(const std::vector<double> &v)
    {
      return Vector<double>(v.begin(), v.end());
    }
  } // namespace io
} // namespace ifem
