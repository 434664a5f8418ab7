#include <ifem/lac/solve_path_choice.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ifem
{
  namespace lac
  {
    SolvePathChoice::SolvePathChoice(const unsigned int trial_steps)
      : trial_steps(std::max(trial_steps, 1u))
      , length(this->trial_steps)
    {
      // the first stint is the capacitance path's trial; its first step sets the path up
      // (skip_next)
    }



    void
    SolvePathChoice::start_stint(const Path p, const unsigned int counted_steps)
    {
      if (p != current)
        {
          ++n_switches;
          skip_next = true;
        }
      current = p;
      length  = counted_steps;
      done    = 0;
      recent.clear();
    }



    void
    SolvePathChoice::record(const double seconds)
    {
      ++n_steps[current];
      // the first step after a change of path pays for taking the path up: not counted
      if (skip_next)
        {
          skip_next = false;
          return;
        }
      recent.push_back(seconds); // the last trial_steps are all that is needed
      if (recent.size() > trial_steps)
        recent.erase(recent.begin());
      const Path other = current == capacitance ? gmres : capacitance;
      // a trial that is already clearly dearer than the other path ends early
      const bool clearly_dearer =
        is_trial && costs[other] >= 0 &&
        std::accumulate(recent.begin(), recent.end(), 0.) > 2. * trial_steps * costs[other];
      if (++done < length && !clearly_dearer)
        return;

      // the stint is over: the path's cost from its last trial_steps counted steps
      costs[current] = std::accumulate(recent.begin(), recent.end(), 0.) / recent.size();
      if (costs[other] < 0 || !is_trial)
        {
          // the other path has not been measured yet, or this was a run: its trial
          is_trial = true;
          start_stint(other, trial_steps);
          return;
        }
      // a trial is over: the cheaper path runs
      const Path   best  = costs[current] <= costs[other] ? current : other;
      const Path   worse = best == current ? other : current;
      const double r     = costs[best] > 0 ? costs[worse] / costs[best] : 1.;
      const double runs  = std::min(1e5, std::max(10., 10. * (r - 1.)));
      is_trial           = false;
      start_stint(best, static_cast<unsigned int>(std::ceil(runs)) * (trial_steps + 1));
    }
  } // namespace lac
} // namespace ifem
