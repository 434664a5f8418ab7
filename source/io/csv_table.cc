#include <ifem/base/input_error.h>
#include <ifem/io/csv_table.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>

namespace ifem
{
  namespace io
  {
    CSVTable::CSVTable(const std::string              &filename,
                       const std::vector<std::string> &columns,
                       const bool                      active,
                       const double                    resume_after)
      : n_columns(columns.size())
    {
      if (!active)
        return;
      std::vector<std::string> kept;
      if (std::isfinite(resume_after))
        {
          std::ifstream old(filename);
          std::string   line;
          std::getline(old, line); // the header
          while (std::getline(old, line))
            {
              const double t = std::atof(line.substr(0, line.find(',')).c_str());
              if (t <= resume_after + 1e-12 * std::max(1., std::abs(resume_after)))
                kept.push_back(line);
            }
        }
      file.open(filename);
      IFEM_CHECK_INPUT(file.good(), "Output/Directory: cannot write '" + filename + "'");
      for (std::size_t i = 0; i < columns.size(); ++i)
        file << (i ? "," : "") << columns[i];
      file << '\n';
      for (const auto &line : kept)
        file << line << '\n';
      file << std::flush;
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
