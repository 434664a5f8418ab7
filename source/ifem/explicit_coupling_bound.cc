#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_vector.h>

#include <ifem/ifem/explicit_coupling_bound.h>

#include <algorithm>
#include <cmath>

namespace ifem
{
  template <int dim>
  ExplicitCouplingBound
  estimate_explicit_coupling_bound(const fluid::NavierStokes<dim>        &fluid,
                                   const double                           fluid_spacing,
                                   const double                           rho,
                                   const solid::LagrangianSolid<dim>     &solid,
                                   const Vector<double>                  &lumped_mass,
                                   const coupling::CouplingOperator<dim> &coupling,
                                   const TrilinosWrappers::MPI::Vector   &boundary_marks,
                                   const double                           half_width,
                                   const double                           elastic_constant,
                                   const double                           excess_density_limit)
  {
    ExplicitCouplingBound bound;
    bound.fluid_spacing        = fluid_spacing;
    bound.half_width           = half_width;
    bound.excess_density_limit = excess_density_limit;

    // the elastic bound
    const double M = solid.get_material().p_wave_modulus();
    bound.elastic  = elastic_constant * (half_width / 2) * (half_width / 2) * fluid_spacing *
                    std::sqrt(rho / M);

    // the spread excess mass, per unit volume: divided by the coupling's node weights
    // V_J = integral of N_J, at this rank's nodes off the boundary
    const double   excess = 1. - rho / solid.density();
    Vector<double> excess_mass(dim * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        excess_mass[dim * n + c] = excess * lumped_mass[solid.node_dofs(n)[c]];
    const IndexSet               &owned = fluid.locally_owned_dofs_set();
    TrilinosWrappers::MPI::Vector spread(owned, boundary_marks.get_mpi_communicator());
    coupling.spread(excess_mass, spread);
    const auto &nodes = coupling.get_nodes();
    double      ratio = 0;
    for (unsigned int J = 0; J < nodes.size(); ++J)
      {
        const auto &dofs = nodes.dofs[J];
        if (!owned.is_element(dofs[0]) || boundary_marks[dofs[0]] > 0 || nodes.weights[J] <= 0)
          continue;
        for (unsigned int c = 0; c < dim; ++c)
          ratio = std::max(ratio, spread[dofs[c]] / (rho * nodes.weights[J]));
      }
    bound.excess_density_ratio =
      Utilities::MPI::max(ratio, boundary_marks.get_mpi_communicator());
    return bound;
  }



  template ExplicitCouplingBound
  estimate_explicit_coupling_bound<2>(const fluid::NavierStokes<2> &,
                                      const double,
                                      const double,
                                      const solid::LagrangianSolid<2> &,
                                      const Vector<double> &,
                                      const coupling::CouplingOperator<2> &,
                                      const TrilinosWrappers::MPI::Vector &,
                                      const double,
                                      const double,
                                      const double);
  template ExplicitCouplingBound
  estimate_explicit_coupling_bound<3>(const fluid::NavierStokes<3> &,
                                      const double,
                                      const double,
                                      const solid::LagrangianSolid<3> &,
                                      const Vector<double> &,
                                      const coupling::CouplingOperator<3> &,
                                      const TrilinosWrappers::MPI::Vector &,
                                      const double,
                                      const double,
                                      const double);
} // namespace ifem
