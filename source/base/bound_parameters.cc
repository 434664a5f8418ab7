#include <deal.II/base/utilities.h>

#include <ifem/base/bound_parameters.h>
#include <ifem/base/input_error.h>

namespace ifem
{
  namespace bound_parameters
  {
    namespace
    {
      std::string
      joined(const std::vector<std::string> &words, const std::string &separator)
      {
        std::string text;
        for (const auto &w : words)
          text += (text.empty() ? "" : separator) + w;
        return text;
      }

      std::string
      number_text(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }

      std::vector<double>
      parse_numbers(const std::string &text, const std::string &path)
      {
        std::vector<double> values;
        for (const auto &s : Utilities::split_string_list(text, ','))
          {
            std::size_t end = 0;
            try
              {
                values.push_back(std::stod(s, &end));
              }
            catch (const std::exception &)
              {
                end = 0;
              }
            IFEM_CHECK_INPUT(end > 0 && end == s.size(),
                             path + ": '" + s + "' is not a number");
          }
        return values;
      }

      std::string
      numbers_text(const std::vector<double> &values)
      {
        std::vector<std::string> words;
        for (const double x : values)
          words.push_back(number_text(x));
        return joined(words, ", ");
      }
    } // namespace



    void
    add_choices(ParameterHandler      &prm,
                const std::string     &entry,
                std::set<std::string> &member,
                const std::string     &names,
                const std::string     &documentation)
    {
      // the default in the order of @p names, as the pattern lists them
      std::vector<std::string> chosen;
      for (const auto &name : Utilities::split_string_list(names, '|'))
        if (member.count(name) == 1)
          chosen.push_back(name);
      prm.declare_entry(entry,
                        joined(chosen, ", "),
                        Patterns::MultipleSelection(names),
                        documentation);
      prm.add_action(entry, [&member](const std::string &text) {
        member.clear();
        for (const auto &name : Utilities::split_string_list(text))
          member.insert(name);
      });
    }



    void
    add_numbers(ParameterHandler    &prm,
                const std::string   &entry,
                const std::string   &path,
                std::vector<double> &member,
                const std::string   &documentation)
    {
      prm.declare_entry(entry, numbers_text(member), Patterns::Anything(), documentation);
      prm.add_action(entry, [&member, path](const std::string &text) {
        member = parse_numbers(text, path);
      });
    }



    void
    add_points(ParameterHandler                 &prm,
               const std::string                &entry,
               const std::string                &path,
               std::vector<std::vector<double>> &member,
               const std::string                &documentation)
    {
      std::vector<std::string> points;
      for (const auto &p : member)
        points.push_back(numbers_text(p));
      prm.declare_entry(entry, joined(points, "; "), Patterns::Anything(), documentation);
      prm.add_action(entry, [&member, path](const std::string &text) {
        member.clear();
        for (const auto &p : Utilities::split_string_list(text, ';'))
          member.push_back(parse_numbers(p, path));
      });
    }
  } // namespace bound_parameters
} // namespace ifem
