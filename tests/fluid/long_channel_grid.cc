// The Turek-Hron channel (GridDescription 'long_channel_with_cylinder', arguments '2.5'):
// the DFG channel with its cylinder, made 2.5 long. Checked against the exact geometry, on
// the coarse mesh refined twice, integrated with the fluid's Q2 mapping (which follows the
// cylinder's polar manifold):
// - the area 2.5 * 0.41 - pi 0.05^2 = 1.0171460184 and the length of each boundary id
//   (0 inlet 0.41, 1 outlet 0.41, 2 the cylinder 2 pi 0.05, 3 the walls 5): their relative
//   errors printed with one digit, the straight ones at round-off, the area's 2e-8 and the
//   cylinder's 2e-6 (the Q2 mapping's polynomial arcs at this resolution);
// - the outlet at x = 2.5, the cylinder's faces at distance 0.05 from (0.2, 0.2) to
//   round-off (one digit printed);
// - the same description with length 2.2 is deal.II's channel_with_cylinder: the same
//   number of cells (regression: the cell counts).
// A description of a 3d grid with this generator, and a length below 2.2, are InputErrors.

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <ifem/base/grid_description.h>
#include <ifem/base/input_error.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>

#include "../test_output.h"

using namespace ifem;

int
main()
{
  GridDescription description;
  description.section             = "Fluid grid";
  description.generator           = "long_channel_with_cylinder";
  description.arguments           = "2.5";
  description.initial_refinements = 2;
  Triangulation<2> tria;
  description.create(tria);
  std::cout << "cells: " << tria.n_active_cells() << "\n";

  const MappingQ<2>     mapping(2);
  const QGauss<2>       cell_quadrature(4);
  const QGauss<1>       face_quadrature(4);
  const FE_Nothing<2>   fe;
  FEValues<2>           fe_values(mapping, fe, cell_quadrature, update_JxW_values);
  FEFaceValues<2>       face_values(mapping, fe, face_quadrature, update_JxW_values);
  double                area = 0, outlet_x = 0, radius_error = 0;
  std::map<int, double> length;
  for (const auto &cell : tria.active_cell_iterators())
    {
      fe_values.reinit(cell);
      for (const double w : fe_values.get_JxW_values())
        area += w;
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            face_values.reinit(cell, f);
            const auto id = cell->face(f)->boundary_id();
            for (const double w : face_values.get_JxW_values())
              length[id] += w;
            for (unsigned int v = 0; v < 2; ++v)
              {
                const Point<2> &x = cell->face(f)->vertex(v);
                if (id == 1)
                  outlet_x = std::max(outlet_x, x[0]);
                if (id == 2)
                  radius_error =
                    std::max(radius_error, std::abs(x.distance(Point<2>(0.2, 0.2)) - 0.05));
              }
          }
    }
  const double pi       = M_PI;
  const auto   relative = [](const double x, const double exact) {
    return test::one_digit(std::abs(x - exact) / exact + 1e-17);
  };
  std::cout << "area: relative error " << relative(area, 2.5 * 0.41 - pi * 0.0025) << "\n";
  const std::map<int, double> exact = {{0, 0.41}, {1, 0.41}, {2, 2 * pi * 0.05}, {3, 5.}};
  for (const auto &[id, l] : length)
    std::cout << "boundary " << id << ": length relative error " << relative(l, exact.at(id))
              << "\n";
  std::cout << "outlet at x = " << outlet_x << ", cylinder vertices off the circle by at most "
            << test::one_digit(radius_error + 1e-17) << "\n";

  Triangulation<2> dfg, same;
  GridGenerator::channel_with_cylinder(dfg);
  description.arguments           = "2.2";
  description.initial_refinements = 0;
  description.create(same);
  std::cout << "length 2.2: " << same.n_active_cells() << " cells, channel_with_cylinder "
            << dfg.n_active_cells() << "\n";

  for (const std::string arguments : {"2.1", "2.5 : x"})
    try
      {
        Triangulation<2> bad;
        description.arguments = arguments;
        description.create(bad);
        std::cout << "'" << arguments << "': no error\n";
      }
    catch (const InputError &e)
      {
        std::cout << "'" << arguments << "': " << e.what() << "\n";
      }
  try
    {
      Triangulation<3> bad;
      description.arguments = "2.5";
      description.create(bad);
      std::cout << "3d: no error\n";
    }
  catch (const InputError &e)
    {
      std::cout << "3d: " << e.what() << "\n";
    }
}
