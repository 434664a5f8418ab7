#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi.templates.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/base/owned_cell_boxes.h>
#include <ifem/coupling/fluid_nodes.h>

#include <map>
#include <unordered_map>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      /** A box of the given half-widths around @p box. */
      template <int dim>
      BoundingBox<dim>
      expanded(const BoundingBox<dim> &box, const Tensor<1, dim> &by)
      {
        Point<dim> lower = box.get_boundary_points().first,
                   upper = box.get_boundary_points().second;
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] -= by[d];
            upper[d] += by[d];
          }
        return BoundingBox<dim>(std::make_pair(lower, upper));
      }
    } // namespace



    template <int dim>
    FluidNodes<dim>::FluidNodes(
      const DoFHandler<dim> &dof_handler,
      const Mapping<dim>    &mapping,
      const std::function<
        Tensor<1, dim>(const typename DoFHandler<dim>::active_cell_iterator &)> &reach,
      const ReachField                                                           field)
      : field(field)
    {
      const auto &fe = dof_handler.get_fe();
      nodes_per_cell = fe.base_element(0).n_dofs_per_cell();
      AssertThrow(fe.n_nonzero_components(0) == 1 && fe.element_multiplicity(0) >= dim,
                  ExcMessage("the fluid element must start with dim scalar velocity "
                             "components"));
      Extents   extents;
      NodeOfDoF node_of_dof;
      add_own_nodes(dof_handler, mapping, reach, node_of_dof, extents);
      if (field == ReachField::continuous)
        make_reach_continuous(dof_handler, extents);
      import_nodes(dof_handler, extents.max_reach, node_of_dof);

      relevant = dof_handler.locally_owned_dofs();
      {
        std::vector<types::global_dof_index> all;
        for (const auto &d : dofs)
          for (const auto i : d)
            all.push_back(i);
        std::sort(all.begin(), all.end());
        relevant.add_indices(all.begin(), all.end());
        relevant.compress();
      }
      find_candidates(dof_handler, mapping, node_of_dof, extents);
    }



    template <int dim>
    void
    FluidNodes<dim>::add_own_nodes(
      const DoFHandler<dim> &dof_handler,
      const Mapping<dim>    &mapping,
      const std::function<
        Tensor<1, dim>(const typename DoFHandler<dim>::active_cell_iterator &)> &reach,
      NodeOfDoF                                                                 &node_of_dof,
      Extents                                                                   &extents)
    {
      const auto     &fe       = dof_handler.get_fe();
      const auto     &velocity = fe.base_element(0);
      const MPI_Comm  comm     = dof_handler.get_communicator();
      const IndexSet &owned    = dof_handler.locally_owned_dofs();

      // the lumped velocity mass: integral of N_J, on the component-0 DoF of each node
      const IndexSet relevant_fluid = DoFTools::extract_locally_relevant_dofs(dof_handler);
      TrilinosWrappers::MPI::Vector mass;
      mass.reinit(owned, relevant_fluid, comm, true);
      {
        QGauss<dim>   quadrature(velocity.degree + 1);
        FEValues<dim> fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
        std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              cell->get_dof_indices(cell_dofs);
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (fe.system_to_component_index(i).first == 0)
                  {
                    double m = 0;
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      m += fe_values.shape_value(i, q) * fe_values.JxW(q);
                    mass[cell_dofs[i]] += m;
                  }
            }
        mass.compress(VectorOperation::add);
      }

      // this rank's own nodes (component-0 DoF locally owned)
      FEValues<dim>                        support(mapping,
                            fe,
                            Quadrature<dim>(velocity.get_unit_support_points()),
                            update_quadrature_points);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      cell_reach.resize(dof_handler.get_triangulation().n_active_cells());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const Tensor<1, dim> r = cell_reach[cell->active_cell_index()] = reach(cell);
            for (unsigned int d = 0; d < dim; ++d)
              {
                extents.max_reach[d] = std::max(extents.max_reach[d], r[d]);
                extents.max_extent[d] =
                  std::max(extents.max_extent[d], cell->extent_in_direction(d));
              }
            support.reinit(cell);
            cell->get_dof_indices(cell_dofs);
            for (unsigned int i = 0; i < nodes_per_cell; ++i)
              {
                const auto dof0 = cell_dofs[fe.component_to_system_index(0, i)];
                if (!owned.is_element(dof0) || node_of_dof.count(dof0))
                  continue;
                node_of_dof[dof0] = positions.size();
                positions.push_back(support.quadrature_point(i));
                weights.push_back(mass[dof0]);
                std::array<types::global_dof_index, dim> node_dofs;
                for (unsigned int c = 0; c < dim; ++c)
                  node_dofs[c] = cell_dofs[fe.component_to_system_index(c, i)];
                dofs.push_back(node_dofs);
              }
          }
      for (unsigned int d = 0; d < dim; ++d)
        extents.max_reach[d] = Utilities::MPI::max(extents.max_reach[d], comm);
    }



    template <int dim>
    void
    FluidNodes<dim>::make_reach_continuous(const DoFHandler<dim> &dof_handler, Extents &extents)
    {
      // the vertex values as a continuous Q1 field, one component per direction
      const auto         &triangulation = dof_handler.get_triangulation();
      const MPI_Comm      comm          = dof_handler.get_communicator();
      DoFHandler<dim>     vertex_dofs(triangulation);
      const FESystem<dim> q1(FE_Q<dim>(1), dim);
      vertex_dofs.distribute_dofs(q1);
      const IndexSet           &owned    = vertex_dofs.locally_owned_dofs();
      const IndexSet            relevant = DoFTools::extract_locally_relevant_dofs(vertex_dofs);
      AffineConstraints<double> hanging(relevant);
      DoFTools::make_hanging_node_constraints(vertex_dofs, hanging);
      hanging.close();

      // sums and counts over the cells around each vertex that is not hanging
      TrilinosWrappers::MPI::Vector sum, count;
      sum.reinit(owned, relevant, comm, true);
      count.reinit(owned, relevant, comm, true);
      std::vector<types::global_dof_index> cell_dofs(q1.n_dofs_per_cell());
      for (const auto &cell : vertex_dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(cell_dofs);
            const Tensor<1, dim> &r = cell_reach[cell->active_cell_index()];
            for (unsigned int i = 0; i < q1.n_dofs_per_cell(); ++i)
              if (!hanging.is_constrained(cell_dofs[i]))
                {
                  sum[cell_dofs[i]] += r[q1.system_to_component_index(i).first];
                  count[cell_dofs[i]] += 1;
                }
          }
      sum.compress(VectorOperation::add);
      count.compress(VectorOperation::add);
      TrilinosWrappers::MPI::Vector mean(owned, comm);
      for (const auto i : owned)
        if (count[i] > 0)
          mean[i] = sum[i] / count[i];
      mean.compress(VectorOperation::insert);
      hanging.distribute(mean);
      TrilinosWrappers::MPI::Vector values(owned, relevant, comm);
      values = mean;

      // per owned cell: its vertex values, and its largest reach for the candidates
      constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;
      vertex_reach.assign(cell_reach.size() * n_vertices, Tensor<1, dim>());
      for (const auto &cell : vertex_dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int c = cell->active_cell_index();
            cell->get_dof_indices(cell_dofs);
            Tensor<1, dim> largest;
            for (unsigned int i = 0; i < q1.n_dofs_per_cell(); ++i)
              {
                const auto [d, v]                   = q1.system_to_component_index(i);
                const double value                  = values[cell_dofs[i]];
                vertex_reach[c * n_vertices + v][d] = value;
                largest[d]                          = std::max(largest[d], value);
              }
            cell_reach[c] = largest;
            for (unsigned int d = 0; d < dim; ++d)
              extents.max_reach[d] = std::max(extents.max_reach[d], largest[d]);
          }
      for (unsigned int d = 0; d < dim; ++d)
        extents.max_reach[d] = Utilities::MPI::max(extents.max_reach[d], comm);
    }



    template <int dim>
    Tensor<1, dim>
    FluidNodes<dim>::reach(const unsigned int c, const Point<dim> &x_unit) const
    {
      if (field == ReachField::per_cell)
        return cell_reach[c];
      // Q1 shape functions: vertex v sits at the corner whose coordinate d is bit d of v
      constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;
      Tensor<1, dim>         a;
      for (unsigned int v = 0; v < n_vertices; ++v)
        {
          double N = 1;
          for (unsigned int d = 0; d < dim; ++d)
            N *= ((v >> d) & 1) ? x_unit[d] : 1 - x_unit[d];
          a += N * vertex_reach[c * n_vertices + v];
        }
      return a;
    }



    template <int dim>
    void
    FluidNodes<dim>::import_nodes(const DoFHandler<dim> &dof_handler,
                                  const Tensor<1, dim>  &max_reach,
                                  NodeOfDoF             &node_of_dof)
    {
      const MPI_Comm comm = dof_handler.get_communicator();
      // nodes of other ranks within reach of this rank's cells: every rank sends the nodes
      // it owns inside the (expanded) bounding boxes of the others
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        {
          const auto local_boxes = owned_cell_boxes(dof_handler.get_triangulation());
          std::vector<BoundingBox<dim>> reach_boxes;
          for (const auto &box : local_boxes)
            reach_boxes.push_back(expanded(box, 1.25 * max_reach));
          const auto         all_boxes = Utilities::MPI::all_gather(comm, reach_boxes);
          const unsigned int me        = Utilities::MPI::this_mpi_process(comm);
          std::map<unsigned int, std::vector<double>> send;
          const unsigned int                          n_own = positions.size();
          for (unsigned int rank = 0; rank < all_boxes.size(); ++rank)
            if (rank != me)
              for (unsigned int n = 0; n < n_own; ++n)
                for (const auto &box : all_boxes[rank])
                  if (box.point_inside(positions[n]))
                    {
                      auto &buffer = send[rank];
                      for (unsigned int d = 0; d < dim; ++d)
                        buffer.push_back(positions[n][d]);
                      buffer.push_back(weights[n]);
                      for (unsigned int c = 0; c < dim; ++c)
                        buffer.push_back(dofs[n][c]);
                      break;
                    }
          const auto received = Utilities::MPI::some_to_some(comm, send);
          for (const auto &[rank, buffer] : received)
            for (std::size_t k = 0; k < buffer.size(); k += 2 * dim + 1)
              {
                Point<dim> x;
                for (unsigned int d = 0; d < dim; ++d)
                  x[d] = buffer[k + d];
                std::array<types::global_dof_index, dim> node_dofs;
                for (unsigned int c = 0; c < dim; ++c)
                  node_dofs[c] = static_cast<types::global_dof_index>(buffer[k + dim + 1 + c]);
                node_of_dof[node_dofs[0]] = positions.size();
                positions.push_back(x);
                weights.push_back(buffer[k + dim]);
                dofs.push_back(node_dofs);
              }
        }
    }



    template <int dim>
    void
    FluidNodes<dim>::find_candidates(const DoFHandler<dim> &dof_handler,
                                     const Mapping<dim>    &mapping,
                                     const NodeOfDoF       &node_of_dof,
                                     const Extents         &extents)
    {
      const auto                          &fe = dof_handler.get_fe();
      FEValues<dim>                        support(mapping,
                            fe,
                            Quadrature<dim>(fe.base_element(0).get_unit_support_points()),
                            update_quadrature_points);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      const Tensor<1, dim>                &max_reach  = extents.max_reach;
      const Tensor<1, dim>                &max_extent = extents.max_extent;

      // buckets of nodes for the neighbour search
      Point<dim> lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] = std::numeric_limits<double>::max();
          upper[d] = -std::numeric_limits<double>::max();
        }
      for (const auto &x : positions)
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::min(lower[d], x[d]);
            upper[d] = std::max(upper[d], x[d]);
          }
      std::array<unsigned int, dim> n_buckets;
      std::array<double, dim>       bucket_size;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double extent = std::max(upper[d] - lower[d], 1e-300);
          // buckets about the size of the larger of a cell and the kernel's reach
          const double size = std::max(max_reach[d], max_extent[d]);
          n_buckets[d]      = std::max(1u, std::min(1024u, unsigned(extent / size)));
          bucket_size[d]    = extent / n_buckets[d];
        }
      auto bucket_of = [&](const Point<dim> &x, const unsigned int d) {
        const int b = int(std::floor((x[d] - lower[d]) / bucket_size[d]));
        return unsigned(std::max(0, std::min(int(n_buckets[d]) - 1, b)));
      };
      unsigned int total_buckets = 1;
      for (unsigned int d = 0; d < dim; ++d)
        total_buckets *= n_buckets[d];
      std::vector<std::vector<unsigned int>> buckets(total_buckets);
      auto flat = [&](const std::array<unsigned int, dim> &b) {
        unsigned int index = 0;
        for (int d = dim - 1; d >= 0; --d)
          index = index * n_buckets[d] + b[d];
        return index;
      };
      for (unsigned int n = 0; n < positions.size(); ++n)
        {
          std::array<unsigned int, dim> b;
          for (unsigned int d = 0; d < dim; ++d)
            b[d] = bucket_of(positions[n], d);
          buckets[flat(b)].push_back(n);
        }

      // per locally owned cell: the nodes within reach of any point of the cell, and the
      // cell's own nodes
      const unsigned int n_cells = dof_handler.get_triangulation().n_active_cells();
      cell_offsets.assign(n_cells + 1, 0);
      own_cell_nodes.assign(n_cells * nodes_per_cell, numbers::invalid_unsigned_int);
      std::vector<std::vector<unsigned int>> per_cell(n_cells);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int c = cell->active_cell_index();
            support.reinit(cell);
            cell->get_dof_indices(cell_dofs);
            // the cell's extent from its nodes (a curved cell may bulge beyond its vertices)
            Point<dim> lo = support.quadrature_point(0), hi = lo;
            for (unsigned int i = 0; i < nodes_per_cell; ++i)
              {
                const auto it = node_of_dof.find(cell_dofs[fe.component_to_system_index(0, i)]);
                AssertThrow(it != node_of_dof.end(), ExcInternalError());
                own_cell_nodes[c * nodes_per_cell + i] = it->second;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    lo[d] = std::min(lo[d], support.quadrature_point(i)[d]);
                    hi[d] = std::max(hi[d], support.quadrature_point(i)[d]);
                  }
              }
            const Tensor<1, dim>         &r = cell_reach[c];
            std::array<unsigned int, dim> b_lo, b_hi;
            for (unsigned int d = 0; d < dim; ++d)
              {
                lo[d] -= r[d] * (1 + 1e-12);
                hi[d] += r[d] * (1 + 1e-12);
                b_lo[d] = bucket_of(lo, d);
                b_hi[d] = bucket_of(hi, d);
              }
            std::array<unsigned int, dim> b = b_lo;
            while (true)
              {
                for (const auto n : buckets[flat(b)])
                  {
                    bool inside = true;
                    for (unsigned int d = 0; d < dim; ++d)
                      inside = inside && positions[n][d] >= lo[d] && positions[n][d] <= hi[d];
                    if (inside)
                      per_cell[c].push_back(n);
                  }
                unsigned int d = 0;
                for (; d < dim; ++d)
                  if (b[d] < b_hi[d])
                    {
                      ++b[d];
                      break;
                    }
                  else
                    b[d] = b_lo[d];
                if (d == dim)
                  break;
              }
          }
      for (unsigned int c = 0; c < n_cells; ++c)
        cell_offsets[c + 1] = cell_offsets[c] + per_cell[c].size();
      cell_nodes.reserve(cell_offsets.back());
      for (auto &list : per_cell)
        cell_nodes.insert(cell_nodes.end(), list.begin(), list.end());
    }



    template class FluidNodes<2>;
    template class FluidNodes<3>;
  } // namespace coupling
} // namespace ifem
