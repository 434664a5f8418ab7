#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/input_error.h>
#include <ifem/base/long_channel_grid.h>
#include <ifem/base/parsed_function.h>

#include <fstream>

namespace ifem
{
  GridDescription::GridDescription(const std::string &section,
                                   const std::string &generator,
                                   const std::string &arguments,
                                   const unsigned int initial_refinements)
    : section(section)
    , generator(generator)
    , arguments(arguments)
    , initial_refinements(initial_refinements)
  {
  }



  void
  GridDescription::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.add_parameter("Generator",
                      generator,
                      "Name of a deal.II GridGenerator function (e.g. hyper_rectangle, "
                      "subdivided_hyper_rectangle, channel_with_cylinder, hyper_ball), or "
                      "long_channel_with_cylinder (2d): channel_with_cylinder made longer "
                      "at its outlet, arguments 'length [: shell region width [: shells [: "
                      "skewness]]]' (Turek-Hron's channel: '2.5'). Ignored when a mesh file "
                      "is given.",
                      Patterns::Anything());
    prm.add_parameter("Arguments",
                      arguments,
                      "Arguments of the generator, separated by colons, in the order of "
                      "the C++ function (points as comma-separated coordinates), e.g. "
                      "'0, 0 : 1, 1 : true' for hyper_rectangle.",
                      Patterns::Anything());
    prm.add_parameter("Mesh file",
                      mesh_file,
                      "A gmsh .msh file to read instead of calling the generator. "
                      "Relative paths are taken from the working directory.",
                      Patterns::Anything());
    prm.add_parameter("Initial global refinements",
                      initial_refinements,
                      "Number of global refinements of the coarse mesh.",
                      Patterns::Integer(0, 12));
    prm.add_parameter("Local refinement",
                      local_refinement,
                      "After the global refinements, refine the cells where an expression of "
                      "the cell centre (x, y, z) is positive, once per expression; several "
                      "expressions separated by '|' are applied in turn (e.g. "
                      "'(x > 0.9) * (x < 1.2) * (y < 0.5)' refines that box once; "
                      "'0.5 - abs(y - 3) | 0.3 - abs(y - 3)' a band twice, its middle more). "
                      "Coordinates before the vertex transformation. Empty: none.",
                      Patterns::Anything());
    prm.add_parameter("Vertex transformation",
                      vertex_transformation,
                      "Moves every vertex after the refinement: dim expressions of x, y "
                      "(, z) separated by ';', the new coordinates (e.g. 'x; y^2' grades a "
                      "mesh towards y = 0). Empty: none. Edges stay straight (or follow the "
                      "generator's manifold).",
                      Patterns::Anything());
    prm.leave_subsection();
  }



  namespace
  {
    /** The grids of ifem's own (not deal.II's GridGenerator) a description may name. */
    bool
    make_own_grid(const std::string &section,
                  const std::string &generator,
                  const std::string &arguments,
                  Triangulation<2>  &tria)
    {
      if (generator != "long_channel_with_cylinder")
        return false;
      const auto          words = Utilities::split_string_list(arguments, ':');
      std::vector<double> values;
      try
        {
          for (const auto &w : words)
            values.push_back(Utilities::string_to_double(w));
        }
      catch (const std::exception &)
        {
          values.clear();
        }
      IFEM_CHECK_INPUT(values.size() >= 1 && values.size() <= 4,
                       section +
                         "/Arguments: long_channel_with_cylinder takes 'length [: "
                         "shell region width [: shells [: skewness]]]', not '" +
                         arguments + "'");
      IFEM_CHECK_INPUT(values[0] >= 2.2 - 1e-12,
                       section + "/Arguments: long_channel_with_cylinder's length " + words[0] +
                         " is shorter than the DFG channel's 2.2");
      long_channel_with_cylinder(tria,
                                 values[0],
                                 values.size() > 1 ? values[1] : 0.03,
                                 values.size() > 2 ? static_cast<unsigned int>(values[2]) : 2,
                                 values.size() > 3 ? values[3] : 2.0);
      return true;
    }

    template <int dim>
    bool
    make_own_grid(const std::string &section,
                  const std::string &generator,
                  const std::string &,
                  Triangulation<dim> &)
    {
      IFEM_CHECK_INPUT(generator != "long_channel_with_cylinder",
                       section + "/Generator: long_channel_with_cylinder is a 2d grid");
      return false;
    }
  } // namespace



  template <int dim>
  void
  GridDescription::create(Triangulation<dim> &tria) const
  {
    if (!mesh_file.empty())
      {
        std::ifstream in(mesh_file);
        IFEM_CHECK_INPUT(in.good(), section + "/Mesh file: cannot open '" + mesh_file + "'");
        GridIn<dim> grid_in(tria);
        try
          {
            grid_in.read_msh(in);
          }
        catch (const std::exception &e)
          {
            throw InputError(section + "/Mesh file: cannot read '" + mesh_file + "' as a " +
                             std::to_string(dim) + "d gmsh mesh: " + e.what());
          }
      }
    else
      {
        try
          {
            if (!make_own_grid(section, generator, arguments, tria))
              GridGenerator::generate_from_name_and_arguments(tria, generator, arguments);
          }
        catch (const InputError &)
          {
            throw;
          }
        catch (const ExceptionBase &e)
          {
            throw InputError(section + "/Generator: cannot make a " + std::to_string(dim) +
                             "d grid with generator '" + generator + "' and arguments '" +
                             arguments + "': " + one_line_message(e));
          }
        catch (const std::exception &e)
          {
            throw InputError(section + "/Generator: cannot make a " + std::to_string(dim) +
                             "d grid with generator '" + generator + "' and arguments '" +
                             arguments + "': " + e.what());
          }
      }
    IFEM_CHECK_INPUT(tria.n_active_cells() > 0,
                     section + ": the grid description produced no cells");
    tria.refine_global(initial_refinements);
    if (!local_refinement.empty())
      for (const auto &expression : Utilities::split_string_list(local_refinement, '|'))
        {
          const auto indicator =
            make_parsed_function<dim>(expression, 1, {}, section + "/Local refinement");
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned() && indicator->value(cell->center()) > 0)
              cell->set_refine_flag();
          tria.execute_coarsening_and_refinement();
        }
    if (!vertex_transformation.empty())
      {
        const auto map = make_parsed_function<dim>(vertex_transformation,
                                                   dim,
                                                   {},
                                                   section + "/Vertex transformation");
        GridTools::transform(
          [&](const Point<dim> &p) {
            Point<dim> q;
            for (unsigned int d = 0; d < dim; ++d)
              q[d] = map->value(p, d);
            return q;
          },
          tria);
      }
  }



  template void
  GridDescription::create(Triangulation<2> &) const;
  template void
  GridDescription::create(Triangulation<3> &) const;
} // namespace ifem
