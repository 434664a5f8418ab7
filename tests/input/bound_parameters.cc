// Entries bound to members (NamedValues::add_parameter, ParameterHandler::add_parameter for a
// flag, bound_parameters::add_choices, add_numbers, add_points): the defaults a handler
// prints are the members' initial values, and parsing a text sets the members to what the
// text says (the expected values below are the texts' own); a later text changes only the
// entries it sets; a word that is not a number is refused naming the entry.

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <ifem/base/bound_parameters.h>
#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>

#include <iostream>
#include <sstream>

using namespace ifem;

namespace
{
  enum class Colour
  {
    red,
    green
  };
  const NamedValues<Colour> colours = {{"red", Colour::red}, {"green", Colour::green}};

  struct Group
  {
    Colour                           colour = Colour::green;
    bool                             flag   = false;
    std::set<std::string>            fields = {"b"};
    std::vector<double>              gravity;
    std::vector<std::vector<double>> points = {{1, 2}};

    void
    add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Group");
      colours.add_parameter(prm, "Colour", colour, "a colour");
      prm.add_parameter("Flag", flag, "a flag");
      bound_parameters::add_choices(prm, "Fields", fields, "a|b|c", "fields");
      bound_parameters::add_numbers(prm, "Gravity", "Group/Gravity", gravity, "numbers");
      bound_parameters::add_points(prm, "Points", "Group/Points", points, "points");
      prm.leave_subsection();
    }

    void
    print(const std::string &label) const
    {
      std::cout << label << ": colour " << colours.name(colour) << ", flag " << flag
                << ", fields";
      for (const auto &f : fields)
        std::cout << " " << f;
      std::cout << ", gravity";
      for (const double g : gravity)
        std::cout << " " << g;
      std::cout << ", points";
      for (const auto &p : points)
        {
          std::cout << " (";
          for (unsigned int d = 0; d < p.size(); ++d)
            std::cout << (d ? " " : "") << p[d];
          std::cout << ")";
        }
      std::cout << "\n";
    }
  };
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    Group            group;
    ParameterHandler prm;
    group.add_parameters(prm);
    group.print("defaults");
    prm.print_parameters(std::cout, ParameterHandler::ShortPRM);
    prm.parse_input_from_string("subsection Group\n"
                                "  set Colour = red\n"
                                "  set Flag = true\n"
                                "  set Fields = a, c\n"
                                "  set Gravity = 0, -9.81\n"
                                "  set Points = 0.5, 0.25; 1e-3, -2\n"
                                "end\n");
    group.print("parsed");
    prm.parse_input_from_string("subsection Group\n  set Flag = false\n  set Points =\nend\n");
    group.print("parsed again");
  }
  {
    Group            group;
    ParameterHandler prm;
    group.add_parameters(prm);
    try
      {
        prm.parse_input_from_string("subsection Group\n  set Gravity = 0, -9.81g\nend\n");
        std::cout << "not refused\n";
      }
    catch (const InputError &e)
      {
        std::cout << "refused: " << e.what() << "\n";
      }
  }
}
