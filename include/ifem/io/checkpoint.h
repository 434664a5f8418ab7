#pragma once

#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <map>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace io
  {
    /**
     * The contents of a checkpoint: named arrays of numbers and named texts, the same on
     * every rank. The solver and the scene decide what goes in (solution vectors, the
     * solid's state, the output series' records); this class only stores and moves them.
     *
     * write() lets rank 0 write the file to `NAME.new` and then rename it to `NAME`: the
     * rename replaces the previous checkpoint at once, so a run that dies while writing
     * leaves the previous checkpoint intact. read() reads it on rank 0 and broadcasts it.
     */
    struct CheckpointData
    {
      std::map<std::string, std::vector<double>> arrays;
      std::map<std::string, std::string>         texts;

      /** The array @p key; InputError naming @p file if it is missing. */
      const std::vector<double> &
      array(const std::string &key) const;

      void
      write(const std::string &filename, const MPI_Comm comm) const;
      static CheckpointData
      read(const std::string &filename, const MPI_Comm comm);
    };

    /** All entries of a distributed vector, on every rank (collective). */
    std::vector<double>
    gather(const TrilinosWrappers::MPI::Vector &vector);

    /** Sets the locally owned entries of @p vector (ghosted or not) from @p values. */
    void
    scatter(const std::vector<double> &values, TrilinosWrappers::MPI::Vector &vector);

    /** A dealii::Vector as a std::vector and back. */
    std::vector<double>
    to_std(const Vector<double> &v);
    Vector<double>
    from_std(const std::vector<double> &v);
  } // namespace io
} // namespace ifem
