#pragma once

#include <deal.II/base/mpi.h>

#include <deal.II/lac/vector.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * Sums @p v over the ranks of @p comm in place (each rank holds its own contributions to a
   * replicated vector, e.g. the solid's nodal forces from the cells it owns).
   */
  inline void
  sum_over_ranks(Vector<double> &v, const MPI_Comm comm)
  {
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      Utilities::MPI::sum(ArrayView<const double>(v.begin(), v.size()),
                          comm,
                          make_array_view(v));
  }

  /**
   * Collective: throws Exception(message) on every rank when @p message is non-empty on any
   * rank (the first such rank's message), so that an error found on one rank stops all of
   * them instead of leaving the others waiting in the next collective call.
   */
  template <typename Exception>
  void
  throw_on_all_ranks_if_any(const std::string &message, const MPI_Comm comm)
  {
    for (const auto &m : Utilities::MPI::all_gather(comm, message))
      if (!m.empty())
        throw Exception(m);
  }
} // namespace ifem
