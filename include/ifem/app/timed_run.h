#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <exception>

namespace ifem
{
  using namespace dealii;
  namespace app
  {

    /**
     * Runs @p body(timer) with a wall-time TimerOutput and prints its summary at the end of
     * a successful run when @p print_summary. The timer must not outlive an exception (its
     * destructor communicates), so an error of @p body is rethrown after it is gone. Every
     * scene runs through this.
     */
    template <typename Body>
    void
    run_timed(const MPI_Comm      comm,
              ConditionalOStream &pcout,
              const bool          print_summary,
              const Body         &body)
    {
      std::exception_ptr error;
      {
        TimerOutput timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times);
        try
          {
            body(timer);
          }
        catch (...)
          {
            error = std::current_exception();
          }
        if (!error && print_summary)
          timer.print_summary();
      }
      if (error)
        std::rethrow_exception(error);
    }
  } // namespace app
} // namespace ifem
