#pragma once

#include <deal.II/base/function_parser.h>

#include <map>
#include <memory>
#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * Makes a FunctionParser<dim> with @p n_components from ';'-separated @p expressions of
   * x, y, z (as many as dim) and t, with @p constants and pi available. Throws InputError
   * naming @p entry when the number of expressions or their syntax is wrong.
   */
  template <int dim>
  std::unique_ptr<FunctionParser<dim>>
  make_parsed_function(const std::string                   &expressions,
                       const unsigned int                   n_components,
                       const std::map<std::string, double> &constants,
                       const std::string                   &entry);

  /** The variable names deal.II's FunctionParser gets: "x,y,t" in 2D, "x,y,z,t" in 3D. */
  template <int dim>
  std::string
  space_time_variables();
} // namespace ifem
