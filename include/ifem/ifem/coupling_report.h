#pragma once

#include <deal.II/grid/tria.h>

#include <deal.II/lac/trilinos_vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/explicit_coupling_bound.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/ifem_solver.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /** min and max over the ranks' locally owned cells of the node spacing h / degree. */
  template <int dim>
  std::pair<double, double>
  node_spacing_range(const Triangulation<dim> &tria,
                     const unsigned int        degree,
                     const MPI_Comm            comm);

  /**
   * The fluid's node spacing (minimum vertex distance / @p degree) at the centre of each
   * active cell of @p solid_tria (in the order of its active cells, reference
   * configuration): the smallest over the fluid cells of @p fluid_tria whose bounding box
   * holds the centre; where none does (a centre outside the fluid), the fluid's smallest.
   * Collective (the fluid's cells are each rank's owned ones; the solid is replicated).
   */
  template <int dim>
  std::vector<double>
  fluid_spacing_at_solid_cells(const Triangulation<dim> &fluid_tria,
                               const Triangulation<dim> &solid_tria,
                               const unsigned int        degree,
                               const MPI_Comm            comm);

  /**
   * 1 on the DoFs of the fluid's boundary faces (where the velocity is usually
   * prescribed), 0 elsewhere; ghosted over the coupling's nodes. Collective.
   */
  template <int dim>
  TrilinosWrappers::MPI::Vector
  boundary_marks(const fluid::NavierStokes<dim>        &fluid,
                 const coupling::CouplingOperator<dim> &coupling);

  /** The number of solid points whose kernel reaches a node with @p marks > 0. Collective. */
  template <int dim>
  unsigned int
  points_reaching_boundary(const coupling::CouplingOperator<dim> &coupling,
                           const TrilinosWrappers::MPI::Vector   &marks);



  /**
   * What the start-up report of an IFEM run says about its coupling besides what the
   * coupling, the physics and the parameters hold: the node spacings of fluid and solid,
   * the solid points that reach the boundary, the explicit coupling's bounds
   * (doc/stability.md) and the run's time step.
   */
  struct CouplingReport
  {
    std::pair<double, double> fluid_spacing; ///< min, max velocity-node spacing h_f
    std::pair<double, double> solid_spacing; ///< min, max node spacing h_s
    unsigned int              fluid_degree         = 2;
    unsigned int              points_near_boundary = 0;
    ExplicitCouplingBound     bound;
    bool                      bdf2      = false; ///< the fluid's time scheme
    double                    time_step = 0;
    double                    duration  = 0; ///< of the run
  };

  /**
   * The start-up lines of the coupling: the kernel and its support in fluid node spacings,
   * the node spacings of fluid and solid and their ratio (Remark iv), the solid points
   * reaching the boundary, the estimated bounds of the explicit coupling against the time
   * step with the warnings and notes they call for, the coupling scheme, gravity and the
   * artificial fluid's stress.
   */
  template <int dim>
  std::string
  describe_coupling(const CouplingReport                    &report,
                    const coupling::CouplingOperator<dim>   &coupling,
                    const typename IFEMSolver<dim>::Physics &physics,
                    const IFEMParameters                    &parameters);
} // namespace ifem
