#pragma once

#include <limits>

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
      /**
       * With @p resume_after set (a restart at that time), the rows of an existing file up
       * to that time are kept and the new rows appended after them; otherwise the file is
       * written anew.
       */
      CSVTable(const std::string              &filename,
               const std::vector<std::string> &columns,
               const bool                      active,
               const double resume_after = std::numeric_limits<double>::quiet_NaN());

      void
      add_row(const std::vector<double> &values);

    private:
      std::ofstream file;
      std::size_t   n_columns;
    };
  } // namespace io
} // namespace ifem
