#include <deal.II/base/mpi.h>

#include <ifem/base/input_error.h>
#include <ifem/ifem/immersed_solid_operator.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <array>
#include <unordered_map>

namespace ifem
{
  template <int dim>
  ImmersedSolidOperator<dim>::ImmersedSolidOperator(
    const coupling::CouplingOperator<dim> &coupling,
    const solid::LagrangianSolid<dim>     &solid,
    const unsigned int                     mass_inverse_terms)
    : coupling(coupling)
    , mass_inverse_terms(mass_inverse_terms)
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
                                  const Vector<double>       &diagonal,
                                  const double                mass_factor)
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
    if (mass_factor != 0)
      {
        // the Gauss points' own mass matrix, in each component (its pattern is within K's:
        // both couple the nodes of a cell)
        const auto *point_map = coupling.get_point_map();
        Assert(point_map, ExcMessage("a mass matrix of the points needs Gauss points"));
        const SparseMatrix<double> &M = point_map->mass_matrix();
        for (unsigned int a = 0; a < M.m(); ++a)
          for (auto it = M.begin(a); it != M.end(a); ++it)
            for (unsigned int c = 0; c < dim; ++c)
              C.add(dim * a + c, dim * it->column() + c, mass_factor * it->value());
      }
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
    const auto        *point_map = coupling.get_point_map();
    const unsigned int n_points = point_map ? point_map->n_points() : point_to_dof.size() / dim;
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
    for (unsigned int I = 0; I < n_points; ++I)
      AssertThrow(found[I],
                  ExcMessage("ImmersedSolidOperator: coupling point " + std::to_string(I) +
                             " has no row of Phi on any rank"));
    P.clear();
    if (!point_map)
      {
        for (unsigned int I = 0; I < n_points; ++I)
          {
            const auto [rank, first, n] = where[I];
            for (unsigned int c = 0; c < dim; ++c)
              {
                for (std::size_t j = first; j < first + n; ++j)
                  P.add(all_dofs[rank][dim * j + c], all_weights[rank][j]);
                P.end_row();
              }
          }
        return;
      }

    // Gauss points: node a's row of M_L^-1 N^T W Phi, sum_p (w_p N_pa / m_a) Phi_p with
    // m_a = sum_p w_p N_pa (the lumped mass of the points' M); rows by fluid node (its
    // component-0 DoF), the same weights in every component
    const unsigned int                                        n_nodes = point_map->n_nodes();
    std::vector<std::vector<std::pair<unsigned int, double>>> points_of_node(n_nodes);
    std::vector<double>                                       lumped(n_nodes, 0.);
    const auto                                               &w = point_map->get_weights();
    for (unsigned int p = 0; p < n_points; ++p)
      for (auto it = point_map->row(p).first; it != point_map->row(p).second; ++it)
        {
          points_of_node[it->first].emplace_back(p, w[p] * it->second);
          lumped[it->first] += w[p] * it->second;
        }
    using Row = std::unordered_map<types::global_dof_index, double>;
    std::unordered_map<types::global_dof_index, const types::global_dof_index *> dofs_of;
    std::vector<Row>                                                             base(n_nodes);
    for (unsigned int a = 0; a < n_nodes; ++a)
      for (const auto &[p, wN] : points_of_node[a])
        {
          const auto [rank, first, n] = where[p];
          for (std::size_t j = first; j < first + n; ++j)
            {
              const types::global_dof_index *dofs_j = &all_dofs[rank][dim * j];
              dofs_of.emplace(dofs_j[0], dofs_j);
              base[a][dofs_j[0]] += wN / lumped[a] * all_weights[rank][j];
            }
        }
    // terms of M^-1 = sum_i E^i M_L^-1, E = I - M_L^-1 M: P_{k+1} = P_0 + E P_k
    std::vector<Row>            rows = base;
    const SparseMatrix<double> &M    = point_map->mass_matrix();
    for (unsigned int k = 0; k < mass_inverse_terms; ++k)
      {
        std::vector<Row> next = base;
        for (unsigned int a = 0; a < n_nodes; ++a)
          {
            for (const auto &[J, v] : rows[a])
              next[a][J] += v;
            for (auto it = M.begin(a); it != M.end(a); ++it)
              for (const auto &[J, v] : rows[it->column()])
                next[a][J] -= it->value() / lumped[a] * v;
          }
        rows.swap(next);
      }
    for (unsigned int a = 0; a < n_nodes; ++a)
      for (unsigned int c = 0; c < dim; ++c)
        {
          for (const auto &[J, v] : rows[a])
            P.add(dofs_of.at(J)[c], v);
          P.end_row();
        }
  }



  template class ImmersedSolidOperator<2>;
  template class ImmersedSolidOperator<3>;
} // namespace ifem
