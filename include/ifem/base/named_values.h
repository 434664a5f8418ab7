#pragma once

#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * The names a parameter file gives the values of an enumeration, in one table: the
   * entry's pattern (a Patterns::Selection of the names, in the table's order) and the
   * conversions both ways come from it, so that a name is written once.
   */
  template <typename Enum>
  class NamedValues
  {
  public:
    NamedValues(std::initializer_list<std::pair<const char *, Enum>> table)
      : table(table.begin(), table.end())
    {
    }

    /** "name0|name1|...", for Patterns::Selection. */
    std::string
    selection() const
    {
      std::string names;
      for (const auto &[name, value] : table)
        names += (names.empty() ? "" : "|") + std::string(name);
      return names;
    }

    /** The pattern of an entry that takes these names. */
    Patterns::Selection
    pattern() const
    {
      return Patterns::Selection(selection());
    }

    /** The value named @p name (which the entry's pattern has accepted). */
    Enum
    value(const std::string &name) const
    {
      for (const auto &[n, v] : table)
        if (name == n)
          return v;
      AssertThrow(false, ExcMessage("'" + name + "' is none of " + selection()));
      return table.front().second;
    }

    /** The name of @p value. */
    std::string
    name(const Enum value) const
    {
      for (const auto &[n, v] : table)
        if (v == value)
          return n;
      AssertThrow(false, ExcMessage("a value without a name in " + selection()));
      return {};
    }

  private:
    std::vector<std::pair<const char *, Enum>> table;
  };
} // namespace ifem
