#include <deal.II/base/exceptions.h>

#include <ifem/base/input_error.h>
#include <ifem/base/step_agreement.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <thread>

namespace ifem
{
  namespace
  {
    // what a rank reports of its step: "" (it went well), or the kind and the message
    const char run_aborted_tag = 'R';
    const char error_tag       = 'E';
  } // namespace



  StepAgreement::StepAgreement(const MPI_Comm        comm_in,
                               const double          timeout,
                               const FaultInjection &injection)
    : comm(MPI_COMM_NULL)
    , timeout(timeout)
    , injection(injection)
  {
    const int ierr = MPI_Comm_dup(comm_in, &comm);
    AssertThrowMPI(ierr);
  }



  StepAgreement::~StepAgreement()
  {
    if (comm != MPI_COMM_NULL)
      MPI_Comm_free(&comm);
  }



  void
  StepAgreement::inject(const bool at_start) const
  {
    if (injection.step != steps_run || injection.at_start != at_start)
      return;
    const unsigned int rank = Utilities::MPI::this_mpi_process(comm);
    if (!injection.ranks.empty() &&
        std::find(injection.ranks.begin(), injection.ranks.end(), rank) ==
          injection.ranks.end())
      return;
    AssertThrow(false,
                ExcMessage(
                  "a failure injected for testing (Failures/Inject failure at step = " +
                  std::to_string(injection.step) + ", " + (at_start ? "start" : "end") +
                  " of the step)"));
  }



  void
  StepAgreement::run(const std::function<void()> &step,
                     const std::function<void()> &undo,
                     const std::string           &label)
  {
    ++steps_run;
    std::string report;
    try
      {
        inject(true);
        step();
        inject(false);
      }
    catch (const RunAborted &e)
      {
        report = run_aborted_tag + std::string(e.what());
      }
    catch (const ExceptionBase &e)
      {
        report = error_tag + one_line_message(e);
      }
    catch (const std::exception &e)
      {
        report = error_tag + std::string(e.what());
      }

    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const bool         failed  = !report.empty();
    if (n_ranks > 1)
      {
        // has any rank failed? A rank whose step failed waits a bounded time for the others
        int         mine = failed ? 1 : 0, any = 0;
        MPI_Request request;
        int         ierr = MPI_Iallreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm, &request);
        AssertThrowMPI(ierr);
        if (!failed)
          {
            ierr = MPI_Wait(&request, MPI_STATUS_IGNORE);
            AssertThrowMPI(ierr);
          }
        else
          {
            const auto deadline =
              std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
            int done = 0;
            while (true)
              {
                ierr = MPI_Test(&request, &done, MPI_STATUS_IGNORE);
                AssertThrowMPI(ierr);
                if (done)
                  break;
                if (std::chrono::steady_clock::now() > deadline)
                  {
                    std::ostringstream message;
                    message << "ifem: run stopped on rank " << rank << " of " << n_ranks << ": "
                            << (report[0] == error_tag ? label + " failed: " : std::string())
                            << report.substr(1) << ". The other ranks did not reach the end of "
                            << "the step within Failures/Agreement timeout = " << timeout
                            << " s (they wait in a collective call the failed rank left): "
                               "all ranks are ended (MPI_Abort, exit status 2); the last "
                               "good state is the last output or checkpoint written\n";
                    std::cout << std::flush;
                    std::cerr << message.str() << std::flush;
                    MPI_Abort(MPI_COMM_WORLD, 2);
                  }
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
              }
          }
        if (any == 0)
          return;
      }
    else if (!failed)
      return;

    // every rank is here: undo the step everywhere, then one message for all
    const std::vector<std::string> reports =
      n_ranks > 1 ? Utilities::MPI::all_gather(comm, report) : std::vector<std::string>{report};
    undo();
    std::vector<unsigned int> failed_ranks;
    for (unsigned int r = 0; r < reports.size(); ++r)
      if (!reports[r].empty())
        failed_ranks.push_back(r);
    const std::string &first = reports[failed_ranks[0]];
    if (first[0] == run_aborted_tag)
      throw RunAborted(first.substr(1));
    std::ostringstream message;
    message << label << " failed";
    if (n_ranks > 1)
      {
        if (failed_ranks.size() == n_ranks)
          message << " on all " << n_ranks << " ranks";
        else
          {
            message << " on rank" << (failed_ranks.size() > 1 ? "s " : " ");
            for (unsigned int i = 0; i < failed_ranks.size(); ++i)
              message << (i ? ", " : "") << failed_ranks[i];
            message << " of " << n_ranks;
          }
      }
    message << " (an error inside the step; it was undone): " << first.substr(1);
    throw RunAborted(message.str());
  }
} // namespace ifem
