#pragma once

#include <deal.II/base/bounding_box.h>

#include <deal.II/grid/tria.h>

#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * A few bounding boxes that together cover the locally owned active cells of @p tria
   * (collective on the triangulation's communicator): what particle insertion and the
   * exchange of ghost nodes need to know of each rank's part of the mesh.
   *
   * The global box of the mesh is split into a coarse grid of bins, about @p n_bins of
   * them with roughly square sides; each owned cell goes to the bin of its centre, and each
   * non-empty bin gives the bounding box of its cells. The boxes may overlap (a cell sticks
   * out of its bin) but every owned cell lies inside one of them, whatever the coordinates
   * of the box and however the mesh is refined. It stands in for
   * GridTools::compute_mesh_predicate_bounding_box, whose merge of boxes fails in deal.II
   * 9.4.1 on some meshes (e.g. boxes with negative coordinates; assertion "couldn't merge
   * bounding boxes!" in debug mode, a crash in release mode).
   */
  template <int dim>
  std::vector<BoundingBox<dim>>
  owned_cell_boxes(const Triangulation<dim> &tria, const unsigned int n_bins = 64);
} // namespace ifem
