#include <deal.II/base/exceptions.h>

#include <ifem/base/input_error.h>

#include <sstream>

namespace ifem
{
  std::string
  one_line_message(const dealii::ExceptionBase &e)
  {
    std::ostringstream info;
    e.print_info(info);
    // deal.II spreads its messages over several indented lines: make them one line
    std::string        text, word;
    std::istringstream words(info.str());
    while (words >> word)
      text += (text.empty() ? "" : " ") + word;
    return text;
  }
} // namespace ifem
