#include <deal.II/base/utilities.h>

#include <ifem/base/expression_list.h>
#include <ifem/base/input_error.h>

namespace ifem
{
  namespace expression_list
  {
    std::string
    trim(const std::string &s)
    {
      return dealii::Utilities::trim(s);
    }



    std::vector<std::string>
    split_conditions(const std::string &text)
    {
      std::vector<std::string> items;
      std::string              current;
      for (std::size_t i = 0; i < text.size(); ++i)
        {
          const bool is_bar     = text[i] == '|';
          const bool double_bar = is_bar && ((i + 1 < text.size() && text[i + 1] == '|') ||
                                             (i > 0 && text[i - 1] == '|'));
          if (is_bar && !double_bar)
            {
              items.push_back(trim(current));
              current.clear();
            }
          else
            current += text[i];
        }
      items.push_back(trim(current));
      std::vector<std::string> nonempty;
      for (const auto &item : items)
        if (!item.empty())
          nonempty.push_back(item);
      return nonempty;
    }



    std::vector<std::string>
    split_fields(const std::string &condition, const unsigned int n_fields)
    {
      std::vector<std::string> fields;
      std::string              rest = condition;
      while (fields.size() + 1 < n_fields)
        {
          const auto pos = rest.find(':');
          if (pos == std::string::npos)
            break;
          fields.push_back(trim(rest.substr(0, pos)));
          rest = rest.substr(pos + 1);
        }
      fields.push_back(trim(rest));
      return fields;
    }



    std::map<std::string, double>
    parse_constants(const std::string &text, const std::string &entry)
    {
      std::map<std::string, double> constants;
      for (const auto &item : dealii::Utilities::split_string_list(text, ','))
        {
          const auto pos = item.find('=');
          IFEM_CHECK_INPUT(pos != std::string::npos,
                           entry + ": expected 'name = value', got '" + item + "'");
          const std::string name  = trim(item.substr(0, pos));
          const std::string value = trim(item.substr(pos + 1));
          try
            {
              std::size_t  used = 0;
              const double v    = std::stod(value, &used);
              IFEM_CHECK_INPUT(used == value.size(), "");
              constants[name] = v;
            }
          catch (...)
            {
              throw InputError(entry + ": the value of '" + name + "' is not a number: '" +
                               value + "'");
            }
        }
      return constants;
    }
  } // namespace expression_list
} // namespace ifem
