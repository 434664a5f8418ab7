#pragma once

#include <deal.II/distributed/tria.h>

#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>

#include <string>

namespace ifem
{
  namespace fluid
  {
    /**
     * Sets the fluid's velocity at @p start_time from "Fluid/Initial velocity" (nothing if the
     * entry is empty; InputError naming it if it is malformed).
     */
    template <int dim>
    void
    apply_initial_velocity(fluid::NavierStokes<dim>             &fluid,
                           const fluid::FluidParameters         &parameters,
                           const fluid::BoundaryConditions<dim> &boundary_conditions,
                           const double                          start_time);

    /**
     * The start-up lines that describe a fluid: cells, DoFs per field, elements, ranks,
     * schemes, the boundary conditions of every boundary id of @p triangulation.
     * Collective (the boundary ids are gathered over the ranks).
     */
    template <int dim>
    std::string
    describe_fluid(const fluid::NavierStokes<dim>                  &fluid,
                   const fluid::FluidParameters                    &parameters,
                   const parallel::distributed::Triangulation<dim> &triangulation,
                   const fluid::BoundaryConditions<dim>            &boundary_conditions,
                   const std::string                               &title);
  } // namespace fluid
} // namespace ifem
