#include <ifem/base/input_error.h>
#include <ifem/ifem/mesh_adaptation_parameters.h>

#include <sstream>

namespace ifem
{
  void
  MeshAdaptationParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh adaptation");
    {
      prm.add_parameter(
        "Levels",
        levels,
        "Refinement levels added to the fluid grid (an IFEM scene) where the solid's kernels "
        "reach, plus a margin; the mesh follows the solid as it moves (refined ahead, "
        "coarsened behind, never below the fluid grid). 0: the fluid grid as it is made. "
        "Needs a fluid grid without Local refinement and a kernel that allows a non-uniform "
        "mesh (rkpm or fe).",
        Patterns::Integer(0, 12));
      prm.add_parameter("Margin",
                        margin,
                        "Width, in cells of the finest level (per direction), of the band "
                        "refined beyond the reach of the kernels of the solid's cells.",
                        Patterns::Double(0));
      prm.add_parameter(
        "Regrid fraction",
        regrid_fraction,
        "The mesh is adapted again when a solid node has moved more than this fraction of "
        "a finest cell (per direction) since the last adaptation; at most Margin, so that "
        "no kernel leaves the finest cells before.",
        Patterns::Double(0));
      prm.add_parameter(
        "Level band",
        level_band,
        "Width, in cells of the finest level (per direction), that each level below the top "
        "adds around the region of the level above it: level top - j is wanted where the "
        "top level is, widened by j times this. 0: the levels in between are the mesh's 2:1 "
        "grading alone, and a regrid whose top region moves beyond that grading refines in "
        "two or more passes (each a transfer of the fluid's state and a new set-up). With a "
        "band wider than the solid's move between regrids (Regrid fraction plus a step's "
        "move), every regrid refines in one pass, at the price of the bands' cells (on the "
        "adaptive falling disk the run is not faster: doc/ifem.md).",
        Patterns::Double(0));
    }
    prm.leave_subsection();
  }



  void
  MeshAdaptationParameters::check() const
  {
    if (!enabled())
      return;
    std::ostringstream message;
    message << "Mesh adaptation/Regrid fraction: " << regrid_fraction
            << " must be positive and at most Mesh adaptation/Margin = " << margin
            << " (otherwise the solid's kernels reach coarser cells before the mesh follows)";
    IFEM_CHECK_INPUT(regrid_fraction > 0 && regrid_fraction <= margin, message.str());
  }
} // namespace ifem
