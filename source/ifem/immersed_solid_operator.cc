#include <deal.II/base/mpi.h>

#include <ifem/base/input_error.h>
#include <ifem/ifem/immersed_solid_operator.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <unordered_map>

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
  ImmersedSolidOperator<dim>::update_row_index() const
  {
    row_of_point.assign(point_to_dof.size() / dim, -1);
    for (unsigned int r = 0; r < coupling.n_local_rows(); ++r)
      row_of_point[coupling.local_row_point(r)] = r;
    for (const int r : row_of_point)
      AssertThrow(r >= 0,
                  ExcMessage("ImmersedSolidOperator: a solid point's row of Phi is on "
                             "another rank (the semi-implicit coupling runs on one MPI "
                             "rank)"));
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::factor_row(const unsigned int                    i,
                                         std::vector<types::global_dof_index> &dofs,
                                         std::vector<double>                  &weights) const
  {
    if (i == 0)
      update_row_index(); // the particles may have been re-sorted since the last call
    const unsigned int I = i / dim, c = i % dim;
    const auto        &nodes = coupling.get_nodes();
    const auto         row   = coupling.local_row(row_of_point[I]);
    dofs.resize(row.size());
    weights.resize(row.size());
    for (unsigned int k = 0; k < row.size(); ++k)
      {
        dofs[k]    = nodes.dofs[row[k].first][c];
        weights[k] = row[k].second;
      }
  }



  template <int dim>
  void
  ImmersedSolidOperator<dim>::for_each_block(const BlockFunction &block) const
  {
    update_row_index();
    const auto &nodes = coupling.get_nodes();

    std::unordered_map<unsigned int, unsigned int> slot_of_node; // fluid node -> column slot
    std::vector<unsigned int>                      column_nodes;
    std::vector<types::global_dof_index>           rows, columns;
    FullMatrix<double>                             G, B;
    for (unsigned int r = 0; r < coupling.n_local_rows(); ++r)
      {
        const unsigned int I = coupling.local_row_point(r);
        // the fluid nodes that C couples point I to: the supports of its neighbours K
        slot_of_node.clear();
        column_nodes.clear();
        for (unsigned int c = 0; c < dim; ++c)
          for (auto it = C.begin(dim * I + c); it != C.end(dim * I + c); ++it)
            for (const auto &[k, w] : coupling.local_row(row_of_point[it->column() / dim]))
              if (slot_of_node.emplace(k, column_nodes.size()).second)
                column_nodes.push_back(k);

        // G = (C Phi)_I: dim rows, dim * |columns| columns
        G.reinit(dim, dim * column_nodes.size());
        for (unsigned int c = 0; c < dim; ++c)
          for (auto it = C.begin(dim * I + c); it != C.end(dim * I + c); ++it)
            {
              const unsigned int K = it->column() / dim, d = it->column() % dim;
              for (const auto &[k, w] : coupling.local_row(row_of_point[K]))
                G(c, dim * slot_of_node[k] + d) += it->value() * w;
            }

        // B = Phi_I^T G
        const auto row = coupling.local_row(r);
        B.reinit(dim * row.size(), G.n());
        rows.resize(dim * row.size());
        for (unsigned int j = 0; j < row.size(); ++j)
          for (unsigned int c = 0; c < dim; ++c)
            {
              rows[dim * j + c] = nodes.dofs[row[j].first][c];
              for (unsigned int col = 0; col < G.n(); ++col)
                B(dim * j + c, col) = row[j].second * G(c, col);
            }
        columns.resize(G.n());
        for (unsigned int s = 0; s < column_nodes.size(); ++s)
          for (unsigned int d = 0; d < dim; ++d)
            columns[dim * s + d] = nodes.dofs[column_nodes[s]][d];
        block(rows, columns, B);
      }
  }



  template class ImmersedSolidOperator<2>;
  template class ImmersedSolidOperator<3>;
} // namespace ifem
