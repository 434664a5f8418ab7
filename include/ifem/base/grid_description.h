#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * How a mesh is made: either a deal.II GridGenerator function named with its arguments
   * (GridGenerator::generate_from_name_and_arguments) or a gmsh `.msh` file, then refined
   * globally a number of times, then locally where expressions of the cell centre are
   * positive, and last its vertices moved by an optional transformation.
   *
   * The same description is used for the fluid box and the solid's reference mesh; each
   * declares and reads its own subsection of the parameter file ("Fluid grid", "Solid
   * grid"), which error messages name.
   */
  struct GridDescription
  {
    /** A description read from no section, with no generator (set the members). */
    GridDescription() = default;

    /**
     * A description that add_parameters() binds to the subsection @p section, with these
     * defaults.
     */
    GridDescription(const std::string &section,
                    const std::string &generator,
                    const std::string &arguments,
                    const unsigned int initial_refinements);

    /** Declares the entries in the subsection named by `section`, bound to the members. */
    void
    add_parameters(ParameterHandler &prm);

    /**
     * Fills @p tria (which must be empty). Throws InputError naming @p section when the
     * generator or its arguments are not understood or the mesh file cannot be read.
     */
    template <int dim>
    void
    create(Triangulation<dim> &tria) const;

    std::string  section = "Grid";
    std::string  generator;
    std::string  arguments;
    std::string  mesh_file;
    unsigned int initial_refinements = 0;
    std::string  vertex_transformation; ///< dim expressions of x, y, z; empty: none
    std::string  local_refinement;      ///< expressions of the cell centre, '|'-separated
  };
} // namespace ifem
