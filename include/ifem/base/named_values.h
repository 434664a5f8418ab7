#pragma once

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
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
   * conversions both ways come from it, so that a name is written once. add_parameter()
   * binds an entry to a member of that type, as ParameterHandler::add_parameter() does for
   * numbers and strings.
   *
   * A table must outlive the handlers it is bound to (a namespace-scope constant).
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

    /**
     * Declares @p entry in the current subsection of @p prm with the pattern of these names
     * and the name of @p member's value as its default, and sets @p member whenever the
     * entry is read. @p member must outlive @p prm's parsing.
     */
    void
    add_parameter(ParameterHandler  &prm,
                  const std::string &entry,
                  Enum              &member,
                  const std::string &documentation) const
    {
      prm.declare_entry(entry, name(member), pattern(), documentation);
      prm.add_action(entry, [this, &member](const std::string &text) { member = value(text); });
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
