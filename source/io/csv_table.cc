#include <ifem/base/input_error.h>
#include <ifem/io/csv_table.h>

#include <iomanip>

namespace ifem
{
  namespace io
  {
    CSVTable::CSVTable(const std::string              &filename,
                       const std::vector<std::string> &columns,
                       const bool                      active)
      : n_columns(columns.size())
    {
      if (!active)
        return;
      file.open(filename);
      IFEM_CHECK_INPUT(file.good(), "Output/Directory: cannot write '" + filename + "'");
      for (std::size_t i = 0; i < columns.size(); ++i)
        file << (i ? "," : "") << columns[i];
      file << '\n' << std::flush;
    }



    void
    CSVTable::add_row(const std::vector<double> &values)
    {
      if (!file.is_open())
        return;
      file << std::setprecision(12);
      for (std::size_t i = 0; i < values.size() && i < n_columns; ++i)
        file << (i ? "," : "") << values[i];
      file << '\n' << std::flush;
    }
  } // namespace io
} // namespace ifem
