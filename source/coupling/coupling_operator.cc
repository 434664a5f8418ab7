#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/particles/data_out.h>

#include <ifem/base/collective.h>
#include <ifem/base/owned_cell_boxes.h>
#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      /**
       * True if every active cell of @p tria on every rank is an axis-parallel box whose
       * cell and faces have the flat manifold: then any MappingQ of the fluid is the
       * affine map of MappingCartesian.
       */
      template <int dim>
      bool
      all_cells_cartesian(const Triangulation<dim> &tria, const MPI_Comm comm)
      {
        bool cartesian = true;
        for (const auto &cell : tria.active_cell_iterators())
          {
            if (!cartesian)
              break;
            if (cell->manifold_id() != numbers::flat_manifold_id)
              cartesian = false;
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->manifold_id() != numbers::flat_manifold_id)
                cartesian = false;
            const BoundingBox<dim> box       = cell->bounding_box();
            const double           tolerance = 1e-12 * cell->diameter();
            for (const unsigned int v : cell->vertex_indices())
              for (unsigned int d = 0; d < dim; ++d)
                if (std::abs(cell->vertex(v)[d] - box.lower_bound(d)) > tolerance &&
                    std::abs(cell->vertex(v)[d] - box.upper_bound(d)) > tolerance)
                  cartesian = false;
          }
        return Utilities::MPI::min(int(cartesian), comm) == 1;
      }
    } // namespace



    template <int dim>
    CouplingOperator<dim>::CouplingOperator(const DoFHandler<dim>       &dof_handler,
                                            const Mapping<dim>          &mapping,
                                            std::unique_ptr<Kernel<dim>> kernel_)
      : dof_handler(dof_handler)
      , mapping(mapping)
      , communicator(dof_handler.get_communicator())
      , kernel(std::move(kernel_))
      , nodes(make_nodes())
      , cartesian(all_cells_cartesian(dof_handler.get_triangulation(), communicator))
      , particles(dof_handler.get_triangulation(),
                  cartesian ? static_cast<const Mapping<dim> &>(cartesian_mapping) : mapping,
                  2 * dim)
    {
      setup_ranks();
    }



    template <int dim>
    FluidNodes<dim>
    CouplingOperator<dim>::make_nodes() const
    {
      kernel->check_mesh(dof_handler);
      FluidNodes<dim> table(
        dof_handler,
        mapping,
        [this](const typename DoFHandler<dim>::active_cell_iterator &cell) {
          return kernel->reach(cell);
        },
        kernel->reach_field());
      kernel->check_nodes(table);
      return table;
    }



    template <int dim>
    void
    CouplingOperator<dim>::setup_ranks()
    {
      const auto local_boxes = owned_cell_boxes(dof_handler.get_triangulation());
      global_boxes           = Utilities::MPI::all_gather(communicator, local_boxes);
      const IndexSet &owned  = dof_handler.locally_owned_dofs();
      ghosted.reinit(owned, nodes.relevant_dofs(), communicator);
      writable.reinit(owned, nodes.relevant_dofs(), communicator, true);
    }



    template <int dim>
    void
    CouplingOperator<dim>::release_mesh()
    {
      particles.clear();
      row_ids.clear();
      row_offsets.assign(1, 0);
      entries.clear();
    }



    template <int dim>
    void
    CouplingOperator<dim>::mesh_changed()
    {
      nodes = make_nodes();
      setup_ranks();
    }



    template <int dim>
    void
    CouplingOperator<dim>::check_all_particles_found(const std::vector<Point<dim>> &points)
    {
      if (particles.n_global_particles() == points.size())
        return;
      std::vector<unsigned int> local_ids;
      for (const auto &p : particles)
        local_ids.push_back(p.get_id());
      std::set<unsigned int> found;
      for (const auto &ids : Utilities::MPI::all_gather(communicator, local_ids))
        found.insert(ids.begin(), ids.end());
      for (unsigned int i = 0; i < points.size(); ++i)
        if (!found.count(i))
          {
            std::ostringstream message;
            message << (point_map ? "coupling point " : "solid point ") << i << " at ("
                    << points[i]
                    << ") is outside the fluid domain (the solid must stay immersed)";
            throw RunAborted(message.str());
          }
    }



    template <int dim>
    void
    CouplingOperator<dim>::insert(const std::vector<Point<dim>> &points)
    {
      // Every rank hands over a contiguous block of the points (rank r: the r-th of P
      // blocks), so that the implicit particle ids follow the order of the points and the
      // search for their cells is shared by the ranks.
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
      const unsigned int rank    = Utilities::MPI::this_mpi_process(communicator);
      AssertThrow(points.size() >= n_ranks,
                  ExcMessage("the coupling needs at least as many solid points as MPI ranks"));
      const std::size_t begin = points.size() * rank / n_ranks;
      const std::size_t end   = points.size() * (rank + 1) / n_ranks;
      particles.clear();
      particles.insert_global_particles(std::vector<Point<dim>>(points.begin() + begin,
                                                                points.begin() + end),
                                        global_boxes);
      // the ids start at the handler's next free index: shift them to 0 ... N-1
      types::particle_index first = std::numeric_limits<types::particle_index>::max();
      for (const auto &p : particles)
        first = std::min(first, p.get_id());
      first = Utilities::MPI::min(first, communicator);
      if (first != 0)
        for (auto &p : particles)
          p.set_id(p.get_id() - first);
      if (particles.n_global_particles() < points.size())
        insert_lost_particles(points);
      check_all_particles_found(points);
    }



    template <int dim>
    void
    CouplingOperator<dim>::insert_lost_particles(const std::vector<Point<dim>> &points)
    {
      // Where curved cells meet across a hanging face, the coarse face and the two finer
      // ones are different curves (each cell's mapping follows the manifold at its own
      // points), so a point may lie in a sliver between them, in no cell by deal.II's test
      // (Turek-Hron's flag at S2 near the cylinder's refined shells: a point 3e-5 of its
      // cell's size outside the finer cell, and outside the coarser one too). Such a point
      // goes to the owned cell found with a tolerance of 1e-4 in reference coordinates, by
      // the lowest rank that finds one.
      std::vector<unsigned int> local_ids;
      for (const auto &p : particles)
        local_ids.push_back(p.get_id());
      std::vector<char> found(points.size(), 0);
      for (const auto &ids : Utilities::MPI::all_gather(communicator, local_ids))
        for (const auto id : ids)
          found[id] = 1;
      const auto                 &tria = dof_handler.get_triangulation();
      const GridTools::Cache<dim> cache(
        tria, cartesian ? static_cast<const Mapping<dim> &>(cartesian_mapping) : mapping);
      const unsigned int        rank = Utilities::MPI::this_mpi_process(communicator);
      std::vector<unsigned int> mine; // the lost points this rank found in an owned cell
      std::vector<std::pair<typename Triangulation<dim>::active_cell_iterator, Point<dim>>>
        cells;
      for (unsigned int i = 0; i < points.size(); ++i)
        if (!found[i])
          {
            try
              {
                const auto [cell, reference] =
                  GridTools::find_active_cell_around_point(cache, points[i], {}, {}, 1e-4);
                if (cell.state() == IteratorState::valid && cell->is_locally_owned())
                  {
                    mine.push_back(i);
                    cells.emplace_back(cell, reference);
                  }
              }
            catch (...)
              {
                // not near any cell of this rank
              }
          }
      // one rank per point: the lowest of those that found it
      std::vector<unsigned int> owner(points.size(), numbers::invalid_unsigned_int);
      const auto                all_mine = Utilities::MPI::all_gather(communicator, mine);
      for (unsigned int r = all_mine.size(); r-- > 0;)
        for (const auto i : all_mine[r])
          owner[i] = r;
      for (unsigned int k = 0; k < mine.size(); ++k)
        if (owner[mine[k]] == rank)
          particles.insert_particle(Particles::Particle<dim>(points[mine[k]],
                                                             cells[k].second,
                                                             mine[k]),
                                    cells[k].first);
      particles.update_cached_numbers();
    }



    template <int dim>
    void
    CouplingOperator<dim>::set_point_map(std::shared_ptr<const PointMap<dim>> map)
    {
      point_map = std::move(map);
    }



    template <int dim>
    std::vector<Point<dim>>
    CouplingOperator<dim>::particle_positions(const std::vector<Point<dim>> &points) const
    {
      return point_map ? point_map->positions(points) : points;
    }



    template <int dim>
    void
    CouplingOperator<dim>::reinit(const std::vector<Point<dim>> &solid_points)
    {
      const auto points = particle_positions(solid_points);
      n_particles       = points.size();
      insert(points);
      build_map();
    }



    template <int dim>
    void
    CouplingOperator<dim>::move(const std::vector<Point<dim>> &solid_points)
    {
      const auto points = particle_positions(solid_points);
      AssertDimension(points.size(), n_particles);
      for (auto &p : particles)
        p.set_location(points[p.get_id()]);
      particles.sort_particles_into_subdomains_and_cells();
      // a particle that moved beyond this rank's ghost layer in one step is lost to the
      // sort: then all are inserted again by a global search
      if (particles.n_global_particles() < n_particles)
        insert(points);
      build_map();
    }



    template <int dim>
    void
    CouplingOperator<dim>::build_map()
    {
      row_ids.clear();
      row_offsets.assign(1, 0);
      entries.clear();
      std::string error;
      const auto &tria = dof_handler.get_triangulation();
      // the particles are stored cell by cell: one pass over them (not over the cells, so
      // that the cost does not grow with the fluid mesh)
      typename DoFHandler<dim>::active_cell_iterator dof_cell;
      for (const auto &p : particles)
        {
          const auto cell = p.get_surrounding_cell();
          if (dof_cell.state() != IteratorState::valid || dof_cell->level() != cell->level() ||
              dof_cell->index() != cell->index())
            dof_cell = typename DoFHandler<dim>::active_cell_iterator(&tria,
                                                                      cell->level(),
                                                                      cell->index(),
                                                                      &dof_handler);
          PointInCell<dim> point{p.get_location(),
                                 p.get_reference_location(),
                                 dof_cell,
                                 static_cast<unsigned int>(p.get_id())};
          try
            {
              kernel->weights(point, nodes, entries);
            }
          catch (const RunAborted &e)
            {
              error = e.what();
              break;
            }
          // a node at the very edge of the support has phi = 0 up to round-off: it is no
          // weight (so that Phi's pattern does not depend on round-off in positions)
          const auto row_begin = entries.begin() + row_offsets.back();
          entries.erase(std::remove_if(row_begin,
                                       entries.end(),
                                       [](const auto &e) {
                                         return std::abs(e.second) < 1e-14;
                                       }),
                        entries.end());
          row_ids.push_back(point.id);
          row_offsets.push_back(entries.size());
        }
      throw_on_all_ranks_if_any<RunAborted>(error, communicator);

      node_is_used.assign(nodes.size(), 0);
      for (const auto &entry : entries)
        node_is_used[entry.first] = 1;
      used_nodes.clear();
      for (unsigned int J = 0; J < node_is_used.size(); ++J)
        if (node_is_used[J])
          used_nodes.push_back(J);
      node_values.resize(dim * nodes.size());
    }



    template <int dim>
    void
    CouplingOperator<dim>::interpolate(const TrilinosWrappers::MPI::Vector &fluid,
                                       Vector<double>                      &solid_values) const
    {
      ghosted = fluid;
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          node_values[dim * J + c] = ghosted[nodes.dofs[J][c]];
      Vector<double>  at_particles;
      Vector<double> &values = point_map ? at_particles : solid_values;
      values.reinit(dim * n_particles);
      for (unsigned int r = 0; r < row_ids.size(); ++r)
        for (std::size_t k = row_offsets[r]; k < row_offsets[r + 1]; ++k)
          {
            const auto &[J, phi] = entries[k];
            for (unsigned int c = 0; c < dim; ++c)
              values[dim * row_ids[r] + c] += phi * node_values[dim * J + c];
          }
      sum_over_ranks(values, communicator);
      if (point_map)
        point_map->to_nodes(at_particles, solid_values);
    }



    template <int dim>
    void
    CouplingOperator<dim>::spread(const Vector<double>          &solid_forces,
                                  TrilinosWrappers::MPI::Vector &fluid_rhs) const
    {
      AssertDimension(solid_forces.size(), dim * n_points());
      Vector<double> at_particles;
      if (point_map)
        point_map->to_points(solid_forces, at_particles);
      const Vector<double> &forces = point_map ? at_particles : solid_forces;
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          node_values[dim * J + c] = 0;
      for (unsigned int r = 0; r < row_ids.size(); ++r)
        for (std::size_t k = row_offsets[r]; k < row_offsets[r + 1]; ++k)
          {
            const auto &[J, phi] = entries[k];
            for (unsigned int c = 0; c < dim; ++c)
              node_values[dim * J + c] += phi * forces[dim * row_ids[r] + c];
          }
      writable = 0;
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          writable[nodes.dofs[J][c]] += node_values[dim * J + c];
      writable.compress(VectorOperation::add);
      fluid_rhs += writable;
    }



    template <int dim>
    double
    CouplingOperator<dim>::max_row_sum_error() const
    {
      double error = 0;
      for (unsigned int r = 0; r < row_ids.size(); ++r)
        {
          double sum = 0;
          for (std::size_t k = row_offsets[r]; k < row_offsets[r + 1]; ++k)
            sum += entries[k].second;
          error = std::max(error, std::abs(sum - 1));
        }
      return Utilities::MPI::max(error, communicator);
    }



    template <int dim>
    std::size_t
    CouplingOperator<dim>::n_nonzeros() const
    {
      return Utilities::MPI::sum(entries.size(), communicator);
    }



    template <int dim>
    void
    CouplingOperator<dim>::write_particles(io::OutputSeries     &series,
                                           const double          time,
                                           const Vector<double> &solid_velocity,
                                           const Vector<double> &solid_force)
    {
      Vector<double> velocity(solid_velocity), force(solid_force);
      if (point_map && velocity.size())
        point_map->evaluate(solid_velocity, velocity);
      if (point_map && force.size())
        point_map->to_points(solid_force, force);
      for (auto &p : particles)
        {
          const auto id         = p.get_id();
          auto       properties = p.get_properties();
          for (unsigned int c = 0; c < dim; ++c)
            {
              properties[c]       = velocity.size() ? velocity[dim * id + c] : 0.;
              properties[dim + c] = force.size() ? force[dim * id + c] : 0.;
            }
        }
      Particles::DataOut<dim>  data_out;
      std::vector<std::string> names(dim, "velocity");
      names.insert(names.end(), dim, "force");
      data_out.build_patches(
        particles,
        names,
        std::vector<DataComponentInterpretation::DataComponentInterpretation>(
          2 * dim, DataComponentInterpretation::component_is_part_of_vector));
      series.write(data_out, time);
    }



    template <int dim>
    std::optional<std::pair<unsigned int, unsigned int>>
    find_coincident_points(const std::vector<Point<dim>> &points,
                           const double                   relative_tolerance)
    {
      if (points.size() < 2)
        return {};
      std::vector<unsigned int> order(points.size());
      for (unsigned int i = 0; i < order.size(); ++i)
        order[i] = i;
      std::sort(order.begin(), order.end(), [&](const unsigned int a, const unsigned int b) {
        for (unsigned int d = 0; d < dim; ++d)
          if (points[a][d] != points[b][d])
            return points[a][d] < points[b][d];
        return a < b;
      });
      Point<dim> lower = points[0], upper = points[0];
      for (const auto &p : points)
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::min(lower[d], p[d]);
            upper[d] = std::max(upper[d], p[d]);
          }
      const double tolerance = relative_tolerance * lower.distance(upper);
      for (unsigned int k = 1; k < order.size(); ++k)
        if (points[order[k - 1]].distance(points[order[k]]) <= tolerance)
          return std::make_pair(std::min(order[k - 1], order[k]),
                                std::max(order[k - 1], order[k]));
      return {};
    }



    template class CouplingOperator<2>;
    template class CouplingOperator<3>;
    template std::optional<std::pair<unsigned int, unsigned int>>
    find_coincident_points(const std::vector<Point<2>> &, const double);
    template std::optional<std::pair<unsigned int, unsigned int>>
    find_coincident_points(const std::vector<Point<3>> &, const double);
  } // namespace coupling
} // namespace ifem
