#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>

#include <ifem/base/input_error.h>
#include <ifem/base/long_channel_grid.h>

#include <cmath>
#include <string>

namespace ifem
{
  void
  long_channel_with_cylinder(Triangulation<2>  &tria,
                             const double       length,
                             const double       shell_region_width,
                             const unsigned int n_shells,
                             const double       skewness)
  {
    constexpr double dfg_length = 2.2, height = 0.41;
    IFEM_CHECK_INPUT(length >= dfg_length - 1e-12,
                     "long_channel_with_cylinder: the length " + std::to_string(length) +
                       " is shorter than the DFG channel's 2.2");
    const types::manifold_id polar = 0, transfinite = 1;

    Triangulation<2> channel;
    GridGenerator::channel_with_cylinder(channel, shell_region_width, n_shells, skewness);
    const unsigned int n_columns =
      static_cast<unsigned int>(std::round((length - dfg_length) / 0.1));
    if (n_columns == 0)
      tria.copy_triangulation(channel);
    else
      {
        // the outlet of channel_with_cylinder has vertices at y = 0, 0.1025, ..., 0.41
        Triangulation<2> extension;
        GridGenerator::subdivided_hyper_rectangle(extension,
                                                  {n_columns, 4},
                                                  Point<2>(dfg_length, 0),
                                                  Point<2>(length, height));
        // (the closest vertices of either mesh are the cylinder's shells, ~1e-3 apart)
        GridGenerator::merge_triangulations(channel, extension, tria, 1e-6, true);
      }

    // manifold ids as channel_with_cylinder sets them (the merge copies those of the
    // cells and faces)
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->manifold_id() == polar)
        cell->set_all_manifold_ids(polar);
      else if (cell->manifold_id() != transfinite)
        cell->set_all_manifold_ids(numbers::flat_manifold_id);
    tria.set_manifold(polar, PolarManifold<2>(Point<2>(0.2, 0.2)));
    tria.set_manifold(transfinite, FlatManifold<2>());
    TransfiniteInterpolationManifold<2> around_cylinder;
    around_cylinder.initialize(tria);
    tria.set_manifold(transfinite, around_cylinder);

    for (const auto &face : tria.active_face_iterators())
      if (face->at_boundary())
        {
          const Point<2> c = face->center();
          if (std::abs(c[0]) < 1e-10)
            face->set_boundary_id(0);
          else if (std::abs(c[0] - length) < 1e-10)
            face->set_boundary_id(1);
          else if (std::abs(c[1]) < 1e-10 || std::abs(c[1] - height) < 1e-10)
            face->set_boundary_id(3);
          else
            face->set_boundary_id(2); // the cylinder
        }
  }
} // namespace ifem
