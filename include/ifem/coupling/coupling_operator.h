#pragma once

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/mapping.h>
#include <deal.II/fe/mapping_cartesian.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/particles/particle_handler.h>

#include <ifem/coupling/fluid_nodes.h>
#include <ifem/coupling/kernel.h>
#include <ifem/coupling/point_map.h>
#include <ifem/io/output_series.h>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    /**
     * The coupling between the solid points and the fluid velocity nodes: the sparse map
     * Phi (one row per solid point, phi_J(x_I) for the fluid nodes J in its kernel's
     * support) and its two uses,
     *
     *   interpolate: v_I = sum_J phi_J(x_I) v_J        (Eq. 21, fluid -> solid)
     *   spread:      b_J += sum_I phi_J(x_I) F_I       (Eq. 22, solid -> fluid right-hand side)
     *
     * which are exact transposes of each other, so that sum_I F_I . v_I = b . v.
     *
     * The solid points are the particles of a Particles::ParticleHandler on the fluid
     * triangulation (particle id = index of the solid point); each rank owns the particles
     * in its cells, computes their rows of Phi, and the interpolated values are summed over
     * the ranks, since the solid is replicated. What does not change with the solid's motion
     * (the node table, the per-cell candidate lists, the nodal weights) is computed once, in
     * the constructor; move() only re-sorts the particles and evaluates their weights.
     */
    template <int dim>
    class CouplingOperator
    {
    public:
      /**
       * @p dof_handler is the fluid's (velocity: components 0 ... dim-1), @p mapping its
       * mapping; both must outlive this object.
       */
      CouplingOperator(const DoFHandler<dim>       &dof_handler,
                       const Mapping<dim>          &mapping,
                       std::unique_ptr<Kernel<dim>> kernel);

      /**
       * Couples at the points of @p map instead of the solid points themselves (call before
       * reinit()): the particles are the map's points, and interpolate() and spread() take
       * and give the solid points' values through it (PointMap: the power and momentum
       * identities hold through the map). nullptr: the solid points are the particles.
       */
      void
      set_point_map(std::shared_ptr<const PointMap<dim>> map);

      /** The map set by set_point_map(), or nullptr. */
      const PointMap<dim> *
      get_point_map() const
      {
        return point_map.get();
      }

      /**
       * Inserts the solid points (the same list on every rank), or the map's points at
       * their positions, as particles and builds Phi. A point outside the fluid domain stops
       * the run naming the point and its position.
       */
      void
      reinit(const std::vector<Point<dim>> &points);

      /** Moves the particles to @p points (same order as in reinit()) and rebuilds Phi. */
      void
      move(const std::vector<Point<dim>> &points);

      /**
       * Before the fluid mesh changes: removes the particles and Phi (which refer to the
       * cells). Until mesh_changed() and reinit(), the operator must not be used.
       */
      void
      release_mesh();

      /**
       * After the fluid mesh (and its DoFHandler) changed: the node table, the ranks' cell
       * boxes and the ghosted vectors anew. reinit() then inserts the points.
       */
      void
      mesh_changed();

      /**
       * Eq. 21: @p solid_values[dim I + c] = sum_J phi_J(x_I) v[dof(J, c)], the same full
       * vector on every rank. @p fluid is a fluid vector without ghost entries.
       */
      void
      interpolate(const TrilinosWrappers::MPI::Vector &fluid,
                  Vector<double>                      &solid_values) const;

      /**
       * Eq. 22: adds sum_I phi_J(x_I) @p solid_forces[dim I + c] to @p fluid_rhs[dof(J, c)]
       * (a fluid vector without ghost entries). @p solid_forces is the same on every rank.
       */
      void
      spread(const Vector<double>          &solid_forces,
             TrilinosWrappers::MPI::Vector &fluid_rhs) const;

      /** The number of solid points (the size of interpolate()'s values, over dim). */
      unsigned int
      n_points() const
      {
        return point_map ? point_map->n_nodes() : n_particles;
      }

      /** The number of coupling points, the particles (the map's points, if one is set). */
      unsigned int
      n_coupling_points() const
      {
        return n_particles;
      }

      /** The number of rows of Phi this rank holds (its particles). */
      unsigned int
      n_local_rows() const
      {
        return row_ids.size();
      }
      /** The coupling point (particle) of local row @p r. */
      unsigned int
      local_row_point(const unsigned int r) const
      {
        return row_ids[r];
      }
      /** Local row @p r of Phi: (node J of get_nodes(), phi_J(x_I)) pairs. */
      ArrayView<const std::pair<unsigned int, double>>
      local_row(const unsigned int r) const
      {
        return {entries.data() + row_offsets[r], row_offsets[r + 1] - row_offsets[r]};
      }

      /** max over rows of |sum_J phi_J(x_I) - 1| (over all ranks). */
      double
      max_row_sum_error() const;

      /** The number of (point, node) pairs in Phi over all ranks. */
      std::size_t
      n_nonzeros() const;

      /**
       * Writes the particles with @p velocity and @p force (dim values per solid point, full
       * vectors; through a point map: the velocity field and the force at the map's points)
       * as a record of @p series at @p time.
       */
      void
      write_particles(io::OutputSeries     &series,
                      const double          time,
                      const Vector<double> &velocity,
                      const Vector<double> &force);

      const Kernel<dim> &
      get_kernel() const
      {
        return *kernel;
      }
      const FluidNodes<dim> &
      get_nodes() const
      {
        return nodes;
      }
      /** The fluid triangulation's communicator. */
      MPI_Comm
      get_communicator() const
      {
        return communicator;
      }

    private:
      /** The node table of the present mesh, with the kernel's checks. */
      FluidNodes<dim>
      make_nodes() const;
      /** The ranks' cell boxes and the ghosted vectors of the present mesh. */
      void
      setup_ranks();
      void
      build_map();
      /** The particles' positions for the solid points @p points. */
      std::vector<Point<dim>>
      particle_positions(const std::vector<Point<dim>> &points) const;
      /** (Re)inserts all points as particles by a global search. */
      void
      insert(const std::vector<Point<dim>> &points);
      /**
       * After insert()'s global search: each of @p points that no rank found is given to
       * an owned cell within a tolerance of 1e-4 in reference coordinates (the sliver
       * between curved cells across a hanging face), if there is one.
       */
      void
      insert_lost_particles(const std::vector<Point<dim>> &points);
      /** Stops the run, naming the first point that is not a particle of any rank. */
      void
      check_all_particles_found(const std::vector<Point<dim>> &points);

      const DoFHandler<dim>       &dof_handler;
      const Mapping<dim>          &mapping;
      MPI_Comm                     communicator;
      std::unique_ptr<Kernel<dim>> kernel;
      FluidNodes<dim>              nodes;
      /** Whether every cell of the fluid mesh is an axis-parallel box with flat manifolds
       * (on every rank): then the particles are sorted into cells with the exact and cheap
       * inverse of MappingCartesian instead of @p mapping's Newton iteration, which took
       * about 60 % of the update of the points on the paper's uniform falling disk
       * (doc/coupling.md, "How Phi is built"). */
      const bool                                 cartesian;
      const MappingCartesian<dim>                cartesian_mapping;
      Particles::ParticleHandler<dim>            particles;
      std::vector<std::vector<BoundingBox<dim>>> global_boxes;
      unsigned int                               n_particles = 0;
      std::shared_ptr<const PointMap<dim>>       point_map;

      // Phi in compressed rows: the local particles' ids and their (node, weight) pairs
      std::vector<unsigned int>                    row_ids;
      std::vector<std::size_t>                     row_offsets;
      std::vector<std::pair<unsigned int, double>> entries;
      /** The nodes the local rows reach (each once, ascending), and a scratch value per
       * node and component: interpolate() and spread() read and write the fluid vectors
       * once per such node instead of once per weight (a global-index lookup each). */
      std::vector<unsigned int>   used_nodes;
      std::vector<char>           node_is_used;
      mutable std::vector<double> node_values;

      mutable TrilinosWrappers::MPI::Vector ghosted;  ///< reads the nodes' velocities
      mutable TrilinosWrappers::MPI::Vector writable; ///< collects the spread forces
    };

    /**
     * Two of @p points that coincide (closer than @p relative_tolerance times the diameter
     * of their bounding box), if any: a solid point given twice has its velocity
     * interpolated twice and its force spread twice, so it doubles both (e.g. a mesh file
     * with duplicated vertices). An empty optional when all points are distinct. Finds every
     * pair of exactly equal points and nearly equal ones that sort next to each other
     * lexicographically.
     */
    template <int dim>
    std::optional<std::pair<unsigned int, unsigned int>>
    find_coincident_points(const std::vector<Point<dim>> &points,
                           const double                   relative_tolerance = 1e-10);
  } // namespace coupling
} // namespace ifem
