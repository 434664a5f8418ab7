#pragma once

namespace ifem
{
  namespace app
  {
    /**
     * The `ifem` command: parses the command line and the scene file, builds the scene it
     * describes and runs it. Returns the process exit status: 0 on success, 1 for bad input
     * (with one message naming the entry), 2 for a run stopped because it went bad.
     * MPI must be initialised by the caller.
     */
    int
    run_application(int argc, char **argv);
  } // namespace app
} // namespace ifem
