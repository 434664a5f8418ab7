#pragma once

#include <stdexcept>
#include <string>

namespace dealii
{
  class ExceptionBase;
}

namespace ifem
{
  /**
   * The additional information of a deal.II exception (what ParameterHandler, GridGenerator
   * or FunctionParser say went wrong) on one line, for an InputError message.
   */
  std::string
  one_line_message(const dealii::ExceptionBase &e);

  /**
   * The error a user can fix: a bad parameter value, a missing file, a boundary id the mesh
   * does not have. The application prints its message (which names the offending entry) and
   * exits with status 1; it never prints a deal.II stack trace for these.
   *
   * Programming errors stay deal.II assertions (Assert/AssertThrow).
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {
    }
  };

  /**
   * A run that was stopped because the numbers went bad (NaN, divergence). The application
   * writes what it was told to write of the last good state and exits with status 2.
   */
  class RunAborted : public std::runtime_error
  {
  public:
    explicit RunAborted(const std::string &message)
      : std::runtime_error(message)
    {
    }
  };
} // namespace ifem

/**
 * Throws ifem::InputError with @p message unless @p condition holds. The message should name
 * the parameter (subsection/entry) that is wrong and what was expected.
 */
#define IFEM_CHECK_INPUT(condition, message) \
  do                                         \
    {                                        \
      if (!(condition))                      \
        throw ::ifem::InputError(message);   \
    }                                        \
  while (false)
