#include <deal.II/base/utilities.h>

#include <deal.II/lac/vector.h>

#include <ifem/base/input_error.h>
#include <ifem/base/parsed_function.h>

#include <cmath>

namespace ifem
{
  template <int dim>
  std::string
  space_time_variables()
  {
    return dim == 2 ? "x,y,t" : (dim == 3 ? "x,y,z,t" : "x,t");
  }



  template <int dim>
  std::unique_ptr<FunctionParser<dim>>
  make_parsed_function(const std::string                   &expressions,
                       const unsigned int                   n_components,
                       const std::map<std::string, double> &constants,
                       const std::string                   &entry)
  {
    const std::vector<std::string> parts = Utilities::split_string_list(expressions, ';');
    IFEM_CHECK_INPUT(parts.size() == n_components,
                     entry + ": expected " + std::to_string(n_components) +
                       " expression(s) separated by ';', got " + std::to_string(parts.size()) +
                       " in '" + expressions + "'");
    for (const auto &p : parts)
      IFEM_CHECK_INPUT(!p.empty(), entry + ": an empty expression in '" + expressions + "'");

    std::map<std::string, double> all_constants = constants;
    all_constants.emplace("pi", M_PI);

    auto function = std::make_unique<FunctionParser<dim>>(n_components);
    try
      {
        function->initialize(space_time_variables<dim>(), parts, all_constants, true);
        // muparser reports most errors only when evaluating:
        Vector<double> values(n_components);
        function->vector_value(Point<dim>(), values);
      }
    catch (const ExceptionBase &e)
      {
        throw InputError(entry + ": cannot parse '" + expressions + "' as functions of (" +
                         space_time_variables<dim>() + "): " + one_line_message(e));
      }
    catch (const std::exception &e)
      {
        throw InputError(entry + ": cannot parse '" + expressions + "': " + e.what());
      }
    return function;
  }



  template std::string
  space_time_variables<2>();
  template std::string
  space_time_variables<3>();
  template std::unique_ptr<FunctionParser<2>>
  make_parsed_function<2>(const std::string &,
                          const unsigned int,
                          const std::map<std::string, double> &,
                          const std::string &);
  template std::unique_ptr<FunctionParser<3>>
  make_parsed_function<3>(const std::string &,
                          const unsigned int,
                          const std::map<std::string, double> &,
                          const std::string &);
} // namespace ifem
