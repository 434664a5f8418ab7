#pragma once

namespace ifem
{
  namespace app
  {
    /** Options of the command line that are not parameters of the scene. */
    struct RunOptions
    {
      /** No TimerOutput table and no wall-clock figures: output that tests can compare. */
      bool print_timing = true;
    };
  } // namespace app
} // namespace ifem
