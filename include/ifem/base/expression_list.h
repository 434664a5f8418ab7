#pragma once

#include <map>
#include <string>
#include <vector>

namespace ifem
{
  /**
   * Small string utilities for the list-valued entries of scene files, where several
   * conditions share one entry: `0 : u, v : 1; 0 | 2, 3 : u, v : 0; 0`.
   */
  namespace expression_list
  {
    /** Splits at single '|' characters (a '||' of muparser is left alone); trims items. */
    std::vector<std::string>
    split_conditions(const std::string &text);

    /**
     * Splits one condition at its first @p n_fields - 1 colons (the last field, the
     * expressions, may hold muparser's '?:').
     */
    std::vector<std::string>
    split_fields(const std::string &condition, const unsigned int n_fields);

    /** Parses "name = value, name = value"; throws InputError naming @p entry. */
    std::map<std::string, double>
    parse_constants(const std::string &text, const std::string &entry);

    /** Removes leading and trailing blanks. */
    std::string
    trim(const std::string &s);
  } // namespace expression_list
} // namespace ifem
