#pragma once

#include <deal.II/base/parameter_handler.h>

#include <set>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * Entries bound to a member (declared once, the member's value their default, the member
   * set whenever the entry is read), as ParameterHandler::add_parameter() binds numbers,
   * strings and flags, for a set of choices and for lists of numbers and points whose
   * pattern stays Anything (their entries' text and messages as before: a bad number is an
   * InputError naming the entry, and the length is checked by whoever knows the dimension).
   * Each declares in the current subsection of @p prm; a member must outlive @p prm's
   * parsing.
   */
  namespace bound_parameters
  {
    /**
     * A Patterns::MultipleSelection entry of @p names ("a|b|c"), as the set of the names
     * chosen.
     */
    void
    add_choices(ParameterHandler      &prm,
                const std::string     &entry,
                std::set<std::string> &member,
                const std::string     &names,
                const std::string     &documentation);

    /**
     * A list of numbers, separated by @p separator, of any length (the scene checks the
     * length it needs); a word that is not a number is an InputError naming @p path, the
     * entry as a message names it ("Solid/Gravity").
     */
    void
    add_numbers(ParameterHandler    &prm,
                const std::string   &entry,
                const std::string   &path,
                std::vector<double> &member,
                const std::string   &documentation);

    /** Points: lists of numbers separated by ',', the points separated by ';'. */
    void
    add_points(ParameterHandler                 &prm,
               const std::string                &entry,
               const std::string                &path,
               std::vector<std::vector<double>> &member,
               const std::string                &documentation);
  } // namespace bound_parameters
} // namespace ifem
