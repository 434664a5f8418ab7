#pragma once

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/dofs/dof_handler.h>

#include <ifem/coupling/kernel.h>
#include <ifem/ifem/mesh_adaptation_parameters.h>
#include <ifem/solid/lagrangian_solid.h>

#include <string>
#include <vector>

namespace ifem
{
  /**
   * The refinement criterion of a fluid mesh that follows the solid: a cell is wanted at
   * the top level (the fluid grid's level + Mesh adaptation/Levels) when its bounding box,
   * widened by the kernel's reach at the top level plus the margin, meets the bounding box
   * of a solid cell in its current configuration; with a level band b (Mesh
   * adaptation/Level band), a cell is wanted at level top - j when its box widened by that
   * plus j b finest cells meets one; every other cell at the fluid grid's level. mark()
   * sets the flags that move the mesh one level towards that; the caller executes them and
   * marks again until nothing is flagged (the mesh's 2:1 balance grades the levels in
   * between). A band wider than the solid's move between regrids makes every regrid's
   * refinement one pass: the cells newly wanted at a level were wanted at the level below
   * at the last regrid, and are there.
   *
   * The widening is that of the top level in every cell (the cell's extent and the
   * kernel's reach halved per missing level), so that the wanted region does not depend on
   * the mesh it is computed on and a refine-coarsen cycle cannot start.
   *
   * regrid_due() tells when the solid has moved far enough since the last adaptation
   * (remember()) for the mesh to follow: a node displaced by more than the regrid fraction
   * of the finest cell's extent in some direction.
   *
   * A checkpoint of an adapted mesh holds mesh_record(), the list of the active cells;
   * a restart, on the mesh that its own start made, applies mark_towards() until nothing is
   * flagged and then has the checkpoint's mesh cell for cell (matches()), with the same
   * partition and DoF numbering on the same number of ranks.
   */
  template <int dim>
  class SolidFollowingRefinement
  {
  public:
    /**
     * @p dof_handler is the fluid's, on its mesh as the fluid grid made it (uniformly
     * refined: its level is the base); @p kernel gives the reach of a point in a cell. Both
     * must outlive this object.
     */
    SolidFollowingRefinement(const MeshAdaptationParameters &parameters,
                             const DoFHandler<dim>          &dof_handler,
                             const coupling::Kernel<dim>    &kernel);

    /** What mark() flagged, over all ranks. */
    struct Flagged
    {
      bool refine  = false;
      bool coarsen = false;
    };

    /**
     * Flags the locally owned cells: refine a wanted cell below the top level, coarsen an
     * unwanted one above the base whose siblings are all unwanted. Collective.
     */
    Flagged
    mark(const std::vector<BoundingBox<dim>> &solid_boxes) const;

    /**
     * The identifiers (CellId) of all active cells of the fluid mesh, over all ranks,
     * sorted and separated by spaces; the same text on every rank. Collective.
     */
    std::string
    mesh_record() const;

    /**
     * Flags the locally owned cells that take the mesh one level towards the one @p record
     * describes: refine a cell that is an ancestor of a recorded cell, coarsen one that
     * descends from a recorded cell. Collective.
     */
    Flagged
    mark_towards(const std::string &record) const;

    /** Whether the mesh's active cells are those of @p record. Collective. */
    bool
    matches(const std::string &record) const;

    /** Whether a point moved more than the regrid fraction since remember(). */
    bool
    regrid_due(const std::vector<Point<dim>> &points) const;

    /** The positions the next regrid_due() compares with. */
    void
    remember(const std::vector<Point<dim>> &points);

    /** The positions of the last remember(). */
    const std::vector<Point<dim>> &
    remembered_points() const
    {
      return remembered;
    }

    unsigned int
    base_level() const
    {
      return base;
    }
    unsigned int
    top_level() const
    {
      return base + parameters.levels;
    }
    /** The smallest cell extent per direction at the top level (over all ranks). */
    const Tensor<1, dim> &
    finest_extent() const
    {
      return finest;
    }

  private:
    /** The flags of every rank's cells (logical or; collective). */
    Flagged
    over_all_ranks(const Flagged &local) const;

    const MeshAdaptationParameters &parameters;
    const DoFHandler<dim>          &dof_handler;
    const coupling::Kernel<dim>    &kernel;
    unsigned int                    base = 0;
    Tensor<1, dim>                  finest;
    std::vector<Point<dim>>         remembered;
  };

  /** The bounding boxes of the solid's cells in the current configuration (its vertices). */
  template <int dim>
  std::vector<BoundingBox<dim>>
  current_cell_boxes(const solid::LagrangianSolid<dim> &solid);
} // namespace ifem
