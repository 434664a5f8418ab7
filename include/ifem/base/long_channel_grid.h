#pragma once

#include <deal.II/grid/tria.h>

namespace ifem
{
  using namespace dealii;

  /**
   * The DFG channel with its cylinder (GridGenerator::channel_with_cylinder: 0.41 high, the
   * cylinder of radius 0.05 at (0.2, 0.2)) made longer than its 2.2 by columns of the
   * downstream cells (0.1 x 0.1025) appended at the outlet: the channel 2.5 long of the
   * Turek-Hron FSI benchmark. @p length must be at least 2.2; its excess is split into
   * columns of cells about 0.1 wide.
   *
   * The manifolds are those of channel_with_cylinder (polar on the cylinder and its
   * shells, id 0; transfinite interpolation around them, id 1; flat elsewhere), and so are
   * the boundary ids: 0 the inlet x = 0, 1 the outlet x = length, 2 the cylinder, 3 the
   * walls y = 0 and y = 0.41.
   *
   * Named `long_channel_with_cylinder` in a grid description, with the arguments
   * 'length : shell region width : shells : skewness' (GridDescription).
   */
  void
  long_channel_with_cylinder(Triangulation<2>  &tria,
                             const double       length,
                             const double       shell_region_width = 0.03,
                             const unsigned int n_shells           = 2,
                             const double       skewness           = 2.0);
} // namespace ifem
