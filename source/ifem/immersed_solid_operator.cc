#include <deal.II/base/mpi.h>

#include <ifem/base/input_error.h>
#include <ifem/ifem/immersed_solid_operator.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <array>

namespace ifem
{
  template <int dim>
  ImmersedSolidOperator<dim>::ImmersedSolidOperator(
    const coupling::CouplingOperator<dim> &coupling,
    const solid::LagrangianSolid<dim>     &solid)
    : coupling(coupling)
    , point_to_dof(dim * solid.n_nodes())
    , dof_to_point(solid.n_dofs())
  {
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        {
          point_to_dof[dim * n + c]           = solid.node_dofs(n)[c];
          dof_to_point[solid.node_dofs(n)[c]] = dim * n + c;
        }
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::set(const SparseMatrix<double> &K,
                                  const double                dt,
                                  const Vector<double>       &diagonal)
  {
    if (point_sparsity.n_rows() != dof_to_point.size())
      {
        DynamicSparsityPattern dsp(dof_to_point.size());
        for (unsigned int i = 0; i < K.m(); ++i)
          for (auto it = K.begin(i); it != K.end(i); ++it)
            dsp.add(dof_to_point[i], dof_to_point[it->column()]);
        point_sparsity.copy_from(dsp);
        C.reinit(point_sparsity);
      }
    C = 0;
    for (unsigned int i = 0; i < K.m(); ++i)
      for (auto it = K.begin(i); it != K.end(i); ++it)
        C.add(dof_to_point[i], dof_to_point[it->column()], dt * it->value());
    for (unsigned int i = 0; i < diagonal.size(); ++i)
      C.add(dof_to_point[i], dof_to_point[i], diagonal[i]);
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::points_to_dofs(const Vector<double> &points,
                                             Vector<double>       &dofs) const
  {
    dofs.reinit(dof_to_point.size(), true);
    for (unsigned int p = 0; p < point_to_dof.size(); ++p)
      dofs[point_to_dof[p]] = points[p];
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::dofs_to_points(const Vector<double> &dofs,
                                             Vector<double>       &points) const
  {
    points.reinit(point_to_dof.size(), true);
    for (unsigned int p = 0; p < point_to_dof.size(); ++p)
      points[p] = dofs[point_to_dof[p]];
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::vmult_points(Vector<double> &z, const Vector<double> &y) const
  {
    z.reinit(y.size(), true);
    C.vmult(z, y);
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::vmult_add(VectorType &dst, const VectorType &src) const
  {
    coupling.interpolate(src, y_points);
    vmult_points(z_points, y_points);
    coupling.spread(z_points, dst);
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::factor_rows(lac::SparseRows &P) const
  {
    // this rank's rows: per point, its id, its number of fluid nodes, their DoFs (dim per
    // node) and weights
    std::vector<types::global_dof_index> dofs;
    std::vector<double>                  weights;
    std::vector<unsigned int>            points;
    const auto                          &nodes = coupling.get_nodes();
    for (unsigned int r = 0; r < coupling.n_local_rows(); ++r)
      {
        const auto row = coupling.local_row(r);
        points.push_back(coupling.local_row_point(r));
        points.push_back(row.size());
        for (const auto &[J, w] : row)
          {
            for (unsigned int c = 0; c < dim; ++c)
              dofs.push_back(nodes.dofs[J][c]);
            weights.push_back(w);
          }
      }
    const MPI_Comm                                    comm = coupling.get_communicator();
    std::vector<std::vector<unsigned int>>            all_points;
    std::vector<std::vector<types::global_dof_index>> all_dofs;
    std::vector<std::vector<double>>                  all_weights;
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      {
        all_points  = Utilities::MPI::all_gather(comm, points);
        all_dofs    = Utilities::MPI::all_gather(comm, dofs);
        all_weights = Utilities::MPI::all_gather(comm, weights);
      }
    else
      {
        all_points  = {std::move(points)};
        all_dofs    = {std::move(dofs)};
        all_weights = {std::move(weights)};
      }

    // where each point's row is: (rank, first node entry, number of nodes)
    const unsigned int                      n_points = point_to_dof.size() / dim;
    std::vector<std::array<std::size_t, 3>> where(n_points, {{0, 0, 0}});
    std::vector<char>                       found(n_points, 0);
    for (unsigned int rank = 0; rank < all_points.size(); ++rank)
      for (std::size_t k = 0, first = 0; k < all_points[rank].size(); k += 2)
        {
          const unsigned int I = all_points[rank][k], n = all_points[rank][k + 1];
          AssertThrow(I < n_points && !found[I],
                      ExcMessage("ImmersedSolidOperator: the rows of Phi do not match the "
                                 "solid's points"));
          where[I] = {{rank, first, n}};
          found[I] = 1;
          first += n;
        }
    P.clear();
    for (unsigned int I = 0; I < n_points; ++I)
      {
        AssertThrow(found[I],
                    ExcMessage("ImmersedSolidOperator: solid point " + std::to_string(I) +
                               " has no row of Phi on any rank"));
        const auto [rank, first, n] = where[I];
        for (unsigned int c = 0; c < dim; ++c)
          {
            for (std::size_t j = first; j < first + n; ++j)
              P.add(all_dofs[rank][dim * j + c], all_weights[rank][j]);
            P.end_row();
          }
      }
  }



  template class ImmersedSolidOperator<2>;
  template class ImmersedSolidOperator<3>;
} // namespace ifem
