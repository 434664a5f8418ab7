#pragma once

#include <deal.II/base/parameter_handler.h>

namespace ifem
{
  using namespace dealii;

  /**
   * How the fluid mesh follows the solid (subsection "Mesh adaptation"): how many levels
   * of refinement are added where the solid's kernels reach, how wide a band beyond them,
   * and how far the solid may move before the mesh is adapted again. Levels = 0 leaves the
   * fluid grid as it is made.
   */
  struct MeshAdaptationParameters
  {
    /** Declares the entries of "Mesh adaptation", each bound to its member. */
    void
    add_parameters(ParameterHandler &prm);

    /** Refuses (InputError) a regrid fraction wider than the margin. */
    void
    check() const;

    bool
    enabled() const
    {
      return levels > 0;
    }

    /** Refinement levels added to the fluid grid around the solid. */
    unsigned int levels = 0;
    /** Width of the band beyond the kernels' reach, in finest cells. */
    double margin = 2;
    /** Adapt again when a solid node has moved this fraction of a finest cell. */
    double regrid_fraction = 1;
    /**
     * Width, in finest cells, that each level below the top adds to the region wanted at
     * the level above it (0: the coarser levels are the mesh's 2:1 grading alone).
     */
    double level_band = 0;
  };
} // namespace ifem
