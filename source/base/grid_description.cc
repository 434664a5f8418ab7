#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/input_error.h>
#include <ifem/base/parsed_function.h>

#include <fstream>

namespace ifem
{
  void
  GridDescription::declare_parameters(ParameterHandler  &prm,
                                      const std::string &section,
                                      const std::string &default_generator,
                                      const std::string &default_arguments,
                                      const unsigned int default_refinements)
  {
    prm.enter_subsection(section);
    prm.declare_entry("Generator",
                      default_generator,
                      Patterns::Anything(),
                      "Name of a deal.II GridGenerator function (e.g. hyper_rectangle, "
                      "subdivided_hyper_rectangle, channel_with_cylinder, hyper_ball). "
                      "Ignored when a mesh file is given.");
    prm.declare_entry("Arguments",
                      default_arguments,
                      Patterns::Anything(),
                      "Arguments of the generator, separated by colons, in the order of "
                      "the C++ function (points as comma-separated coordinates), e.g. "
                      "'0, 0 : 1, 1 : true' for hyper_rectangle.");
    prm.declare_entry("Mesh file",
                      "",
                      Patterns::Anything(),
                      "A gmsh .msh file to read instead of calling the generator. "
                      "Relative paths are taken from the working directory.");
    prm.declare_entry("Initial global refinements",
                      std::to_string(default_refinements),
                      Patterns::Integer(0, 12),
                      "Number of global refinements of the coarse mesh.");
    prm.declare_entry("Local refinement",
                      "",
                      Patterns::Anything(),
                      "After the global refinements, refine the cells where an expression of "
                      "the cell centre (x, y, z) is positive, once per expression; several "
                      "expressions separated by '|' are applied in turn (e.g. "
                      "'(x > 0.9) * (x < 1.2) * (y < 0.5)' refines that box once; "
                      "'0.5 - abs(y - 3) | 0.3 - abs(y - 3)' a band twice, its middle more). "
                      "Coordinates before the vertex transformation. Empty: none.");
    prm.declare_entry("Vertex transformation",
                      "",
                      Patterns::Anything(),
                      "Moves every vertex after the refinement: dim expressions of x, y "
                      "(, z) separated by ';', the new coordinates (e.g. 'x; y^2' grades a "
                      "mesh towards y = 0). Empty: none. Edges stay straight (or follow the "
                      "generator's manifold).");
    prm.leave_subsection();
  }



  void
  GridDescription::parse_parameters(ParameterHandler &prm, const std::string &name)
  {
    section = name;
    prm.enter_subsection(section);
    generator             = prm.get("Generator");
    arguments             = prm.get("Arguments");
    mesh_file             = prm.get("Mesh file");
    initial_refinements   = prm.get_integer("Initial global refinements");
    vertex_transformation = prm.get("Vertex transformation");
    local_refinement      = prm.get("Local refinement");
    prm.leave_subsection();
  }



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
            GridGenerator::generate_from_name_and_arguments(tria, generator, arguments);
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
