#pragma once

#include <deal.II/base/mpi.h>

#include <functional>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * Ends a failed time step the same way on every MPI rank.
   *
   * A step can fail on some ranks only, or somewhere in the middle: a distributed direct
   * solver (MUMPS through Amesos) reports an error, a deal.II AssertThrow fires, a check
   * of the numbers throws RunAborted. If the failed rank simply left, the others would
   * wait forever in the step's next collective call. run() takes the step and the way to
   * undo it. After the step, every rank reports to the others whether its step failed
   * (one small reduction on a communicator of its own, so that it cannot match a
   * collective call of the step). Then:
   * - if every rank comes to that report (the usual case: the checks of the numbers are
   *   collective, and MUMPS's error information is global), every rank calls undo() and throws RunAborted with the
   *   first failed rank's message, so that the caller writes the last good state and the
   *   application exits with status 2 on every rank;
   * - if a rank whose step failed waits for the others longer than the timeout, they are
   *   waiting in a collective call that it left: it prints its message and ends the job
   *   with MPI_Abort (exit status 2). The last good state is then the last output or
   *   checkpoint written.
   *
   * A RunAborted's message is passed on as it is; another exception (a solver's, an
   * assertion's) is put on one line and named as an error inside the step.
   *
   * For testing these paths, a FaultInjection makes chosen ranks throw a deal.II exception
   * at the start or at the end of a chosen step.
   */
  class StepAgreement
  {
  public:
    /** A deliberate failure, for tests of the failure path. */
    struct FaultInjection
    {
      /** The step (counted from 1 by run()) that fails; 0: none. */
      unsigned int step = 0;
      /**
       * Before the step's work (the other ranks then wait in its first collective call) or
       * after it (they reach the report).
       */
      bool at_start = false;
      /** The ranks that fail; empty: all. */
      std::vector<unsigned int> ranks;
    };

    /**
     * Works on a duplicate of @p comm. @p timeout is in seconds (how long a rank whose step
     * failed waits for the others).
     */
    StepAgreement(const MPI_Comm comm, const double timeout, const FaultInjection &injection);

    ~StepAgreement();

    StepAgreement(const StepAgreement &) = delete;
    StepAgreement &
    operator=(const StepAgreement &) = delete;

    /**
     * Collective: runs @p step; if it failed on any rank, calls @p undo on every rank and
     * throws RunAborted on every rank. @p label names the step in the message of a failure
     * that is not a RunAborted (e.g. "the step to t = 0.25").
     */
    void
    run(const std::function<void()> &step,
        const std::function<void()> &undo,
        const std::string           &label);

  private:
    MPI_Comm       comm;
    double         timeout;
    FaultInjection injection;
    unsigned int   steps_run = 0;

    /** Throws the injected failure if it is due at this step, place and rank. */
    void
    inject(const bool at_start) const;
  };
} // namespace ifem
