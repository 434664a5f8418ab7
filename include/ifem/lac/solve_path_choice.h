#pragma once

#include <array>
#include <vector>

namespace ifem
{
  namespace lac
  {
    /**
     * Chooses, step by step and by measured wall time, between the two ways
     * AddedOperatorSolver has of solving (J + L) x = b while J stays the same: the
     * capacitance matrix with J's factorisation, and GMRES preconditioned by a factorisation
     * of J + L. Neither is cheaper everywhere: the capacitance path costs two
     * back-substitutions and a dense system of the band's size per step, the GMRES path a
     * sparse factorisation whenever the solid has moved enough; which one wins depends on
     * the band's size and on how fast the solid moves (doc/ifem.md has measurements).
     *
     * The rule, in stints of steps on one path:
     *   - the first step after a change of path, which pays for taking the path up again
     *     (catching up on J^{-1} and a new dense LU, or a new factorisation of J + L), is
     *     not counted; a stint lasts until it has counted its steps (the step after a
     *     change of J, a regrid, is counted: either path pays its set-up there, and again
     *     at every regrid);
     *   - a trial counts `trial_steps` steps on one path; their mean wall time is the
     *     path's cost; a trial ends early once its counted steps have cost more than twice
     *     what the other path would have spent on the whole trial;
     *   - the first two stints are trials of the capacitance path and of GMRES;
     *   - after a trial, the path with the lower cost runs for
     *     `max(10, 10 (r - 1)) (trial_steps + 1)` counted steps, r the ratio of the costs, so
     *     that the next trial of the dearer path costs at most about a tenth of the time
     *     saved (the running path's cost is then the mean of its last `trial_steps` steps);
     *     then the other path has a trial again, and so on.
     * The costs are the wall times the caller measures (on several ranks the largest over
     * them, so that every rank makes the same choice).
     */
    class SolvePathChoice
    {
    public:
      enum Path : unsigned int
      {
        capacitance = 0,
        gmres       = 1
      };

      explicit SolvePathChoice(const unsigned int trial_steps = 4);

      /** The path for the next step. */
      Path
      path() const
      {
        return current;
      }

      /** The step just solved by path() took @p seconds; path() may change. */
      void
      record(const double seconds);

      /** Steps solved by @p p so far. */
      unsigned int
      steps(const Path p) const
      {
        return n_steps[p];
      }

      /** Changes of path so far. */
      unsigned int
      switches() const
      {
        return n_switches;
      }

      /** The last measured cost of @p p, seconds per step (negative before a trial). */
      double
      cost(const Path p) const
      {
        return costs[p];
      }

    private:
      void
      start_stint(const Path p, const unsigned int counted_steps);

      const unsigned int          trial_steps;
      Path                        current = capacitance;
      unsigned int                length;           ///< counted steps of this stint
      unsigned int                done      = 0;    ///< counted so far
      bool                        is_trial  = true; ///< this stint is a trial
      bool                        skip_next = true; ///< the next step is not counted
      std::vector<double>         recent;           ///< its last trial_steps counted costs
      std::array<double, 2>       costs      = {{-1., -1.}};
      std::array<unsigned int, 2> n_steps    = {{0, 0}};
      unsigned int                n_switches = 0;
    };
  } // namespace lac
} // namespace ifem
