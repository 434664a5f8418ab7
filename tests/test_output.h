#pragma once

// Printing shared by the unit-test programs under tests/: a number whose order of magnitude
// is what a test asserts (a round-off residual) is printed with one digit, so that the
// expected output pins the order and numdiff's absolute tolerance states the bound.

#include <iomanip>
#include <sstream>
#include <string>

namespace ifem
{
  namespace test
  {
    /** @p x in scientific notation with one digit, e.g. "3e-16". */
    inline std::string
    one_digit(const double x)
    {
      std::ostringstream s;
      s << std::scientific << std::setprecision(0) << x;
      return s.str();
    }
  } // namespace test
} // namespace ifem
