#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace ifem
{
  namespace io
  {
    /**
     * A CSV time series of scalar quantities (drag, lift, pressures, a tip position): one
     * header line, then one row per call of add_row(). Only the rank that creates it with
     * @p active = true writes; rows are flushed at once so that a stopped run keeps them.
     */
    class CSVTable
    {
    public:
      CSVTable(const std::string              &filename,
               const std::vector<std::string> &columns,
               const bool                      active);

      void
      add_row(const std::vector<double> &values);

    private:
      std::ofstream file;
      std::size_t   n_columns;
    };
  } // namespace io
} // namespace ifem
