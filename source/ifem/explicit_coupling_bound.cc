#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/trilinos_vector.h>

#include <ifem/ifem/explicit_coupling_bound.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ifem
{
  template <int dim>
  ExplicitCouplingBound
  estimate_explicit_coupling_bound(const fluid::NavierStokes<dim>        &fluid,
                                   const unsigned int                     k_f,
                                   const double                           rho,
                                   const solid::LagrangianSolid<dim>     &solid,
                                   const Vector<double>                  &lumped_mass,
                                   const coupling::CouplingOperator<dim> &coupling,
                                   const double                           half_width,
                                   const double                           elastic_constant,
                                   const double                           excess_density_limit)
  {
    const auto    &dof_handler = fluid.get_dof_handler();
    const MPI_Comm comm        = dof_handler.get_communicator();
    const auto    &fe          = dof_handler.get_fe();

    ExplicitCouplingBound bound;
    bound.half_width           = half_width;
    bound.excess_density_limit = excess_density_limit;

    // h_f, and V_J = integral of the velocity shape functions; the velocity DoFs on the
    // boundary are left out of the excess density (held by Dirichlet conditions there)
    TrilinosWrappers::MPI::Vector        volume(fluid.locally_owned_dofs_set(), comm);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
    std::vector<types::global_dof_index> boundary;
    Vector<double>                       local(fe.n_dofs_per_cell());
    const QGauss<dim>                    quadrature(k_f + 1);
    FEValues<dim>                        fe_values(fluid.get_mapping(),
                            fe,
                            quadrature,
                            update_values | update_JxW_values);
    double                               h_f = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          h_f = std::min(h_f, cell->minimum_vertex_distance() / k_f);
          fe_values.reinit(cell);
          local = 0;
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            if (fe.system_to_component_index(i).first < dim)
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                local[i] += fe_values.shape_value(i, q) * fe_values.JxW(q);
          cell->get_dof_indices(dofs);
          volume.add(dofs, local);
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                face->get_dof_indices(face_dofs);
                boundary.insert(boundary.end(), face_dofs.begin(), face_dofs.end());
              }
        }
    volume.compress(VectorOperation::add);
    bound.fluid_spacing = Utilities::MPI::min(h_f, comm);

    // the elastic bound
    const double M = solid.get_material().p_wave_modulus();
    bound.elastic  = elastic_constant * (half_width / 2) * (half_width / 2) *
                    bound.fluid_spacing * std::sqrt(rho / M);

    // the spread excess mass, per unit volume
    const double   excess = 1. - rho / solid.density();
    Vector<double> excess_mass(dim * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        excess_mass[dim * n + c] = excess * lumped_mass[solid.node_dofs(n)[c]];
    TrilinosWrappers::MPI::Vector spread(fluid.locally_owned_dofs_set(), comm);
    coupling.spread(excess_mass, spread);
    std::sort(boundary.begin(), boundary.end());
    double ratio = 0;
    for (const auto i : fluid.locally_owned_dofs_set())
      if (volume[i] > 0 && !std::binary_search(boundary.begin(), boundary.end(), i))
        ratio = std::max(ratio, spread[i] / (rho * volume[i]));
    bound.excess_density_ratio = Utilities::MPI::max(ratio, comm);
    return bound;
  }



  template ExplicitCouplingBound
  estimate_explicit_coupling_bound<2>(const fluid::NavierStokes<2> &,
                                      const unsigned int,
                                      const double,
                                      const solid::LagrangianSolid<2> &,
                                      const Vector<double> &,
                                      const coupling::CouplingOperator<2> &,
                                      const double,
                                      const double,
                                      const double);
  template ExplicitCouplingBound
  estimate_explicit_coupling_bound<3>(const fluid::NavierStokes<3> &,
                                      const unsigned int,
                                      const double,
                                      const solid::LagrangianSolid<3> &,
                                      const Vector<double> &,
                                      const coupling::CouplingOperator<3> &,
                                      const double,
                                      const double,
                                      const double);
} // namespace ifem
