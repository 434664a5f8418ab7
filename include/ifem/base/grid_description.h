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
    /** Declares the entries in the subsection @p section of @p prm. */
    static void
    declare_parameters(ParameterHandler  &prm,
                       const std::string &section,
                       const std::string &default_generator   = "hyper_cube",
                       const std::string &default_arguments   = "0: 1: false",
                       const unsigned int default_refinements = 3);

    /** Reads the entries of the subsection @p section of @p prm (and remembers its name). */
    void
    parse_parameters(ParameterHandler &prm, const std::string &section);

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
