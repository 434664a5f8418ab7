#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_vector.h>

#include <ifem/ifem/explicit_coupling_bound.h>

#include <algorithm>
#include <cmath>

namespace ifem
{
  template <int dim>
  Vector<double>
  excess_masses(const solid::LagrangianSolid<dim> &solid,
                const Vector<double>              &lumped_mass,
                const double                       rho)
  {
    const double   excess = 1. - rho / solid.density();
    Vector<double> excess_mass(dim * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        excess_mass[dim * n + c] = excess * lumped_mass[solid.node_dofs(n)[c]];
    return excess_mass;
  }



  template <int dim>
  SolidOperator
  solid_mode_operator(const solid::LagrangianSolid<dim> &solid,
                      const Vector<double>              &lumped_mass,
                      const double                       rho,
                      const double                       mass_weight,
                      const double                       stiffness_weight,
                      const SparseMatrix<double>        &stiffness,
                      const coupling::PointMap<dim>     *consistent_mass)
  {
    Vector<double> mass = excess_masses(solid, lumped_mass, rho);
    for (auto &m : mass)
      m = mass_weight * std::max(m, 0.);
    // the solid DoF of each entry dim I + c
    std::vector<types::global_dof_index> dof(mass.size());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        dof[dim * n + c] = solid.node_dofs(n)[c];
    const double factor = stiffness_weight;
    if (consistent_mass)
      {
        const double scale =
          mass_weight * std::max(solid.density() - rho, 0.); // (1 - rho/rho_s) rho_s
        return [consistent_mass, scale, dof, factor, &stiffness](const Vector<double> &x,
                                                                 Vector<double>       &Gx) {
          Vector<double> x_dofs(stiffness.n()), Kx(stiffness.m());
          for (unsigned int i = 0; i < x.size(); ++i)
            x_dofs[dof[i]] = x[i];
          stiffness.vmult(Kx, x_dofs);
          consistent_mass->mass_vmult(x, Gx);
          for (unsigned int i = 0; i < x.size(); ++i)
            Gx[i] = scale * Gx[i] + factor * Kx[dof[i]];
        };
      }
    return [mass, dof, factor, &stiffness](const Vector<double> &x, Vector<double> &Gx) {
      Vector<double> x_dofs(stiffness.n()), Kx(stiffness.m());
      for (unsigned int i = 0; i < x.size(); ++i)
        x_dofs[dof[i]] = x[i];
      stiffness.vmult(Kx, x_dofs);
      Gx.reinit(x.size());
      for (unsigned int i = 0; i < x.size(); ++i)
        Gx[i] = mass[i] * x[i] + factor * Kx[dof[i]];
    };
  }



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
                                   const double                           elastic_constant)
  {
    ExplicitCouplingBound bound;
    bound.fluid_spacing = fluid_spacing;
    bound.half_width    = half_width;

    // the elastic bound
    const double M = solid.get_material().p_wave_modulus();
    bound.elastic  = elastic_constant * (half_width / 2) * (half_width / 2) * fluid_spacing *
                    std::sqrt(rho / M);

    // the spread excess mass, per unit volume: divided by the coupling's node weights
    // V_J = integral of N_J, at this rank's nodes off the boundary
    const Vector<double>          excess_mass = excess_masses(solid, lumped_mass, rho);
    const IndexSet               &owned       = fluid.locally_owned_dofs_set();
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



  template Vector<double>
  excess_masses(const solid::LagrangianSolid<2> &, const Vector<double> &, const double);
  template Vector<double>
  excess_masses(const solid::LagrangianSolid<3> &, const Vector<double> &, const double);
  template SolidOperator
  solid_mode_operator(const solid::LagrangianSolid<2> &,
                      const Vector<double> &,
                      const double,
                      const double,
                      const double,
                      const SparseMatrix<double> &,
                      const coupling::PointMap<2> *);
  template SolidOperator
  solid_mode_operator(const solid::LagrangianSolid<3> &,
                      const Vector<double> &,
                      const double,
                      const double,
                      const double,
                      const SparseMatrix<double> &,
                      const coupling::PointMap<3> *);
  template ExplicitCouplingBound
  estimate_explicit_coupling_bound<2>(const fluid::NavierStokes<2> &,
                                      const double,
                                      const double,
                                      const solid::LagrangianSolid<2> &,
                                      const Vector<double> &,
                                      const coupling::CouplingOperator<2> &,
                                      const TrilinosWrappers::MPI::Vector &,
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
                                      const double);
} // namespace ifem
