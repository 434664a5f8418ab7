#pragma once

#include <cmath>

namespace ifem
{
  /**
   * How a run's time steps cover a span of time: the number of steps and the size of the
   * last. The time of a long run is a sum of many steps and carries their round-off (about
   * N^2 1e-16 of a step after N steps); a resumed run counts its steps from that time. So a
   * count or a last step that is a whole number of steps, or dt, to within 1e-4 of a step is
   * taken as that: a leftover of 1e-8 steps would otherwise be a step of its own (after a
   * resume at t = 3 of Turek-Hron FSI3, a last step of about 1e-13 s, whose forces divided by
   * it were 1e7 times too large) or a last step of another size (a new factorisation).
   */
  struct TimeSteps
  {
    /** The steps of size @p dt that cover @p span (rounded up unless within 1e-4 of a whole
     * number). */
    static unsigned int
    count(const double span, const double dt)
    {
      const double steps   = span / dt;
      const double nearest = std::round(steps);
      return static_cast<unsigned int>(std::abs(steps - nearest) < 1e-4 ? nearest :
                                                                          std::ceil(steps));
    }

    /** The last step: @p remaining, unless it is @p dt to within 1e-4 dt. */
    static double
    last(const double remaining, const double dt)
    {
      return std::abs(remaining - dt) > 1e-4 * dt ? remaining : dt;
    }
  };
} // namespace ifem
