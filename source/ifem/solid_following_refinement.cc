#include <deal.II/base/mpi.h>

#include <deal.II/boost_adaptors/bounding_box.h>

#include <deal.II/numerics/rtree.h>

#include <ifem/ifem/solid_following_refinement.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace ifem
{
  namespace
  {
    /** The extent of @p cell per direction (of its vertices' bounding box). */
    template <typename Cell>
    Tensor<1, Cell::AccessorType::dimension>
    extent(const Cell &cell)
    {
      constexpr int          dim = Cell::AccessorType::dimension;
      const BoundingBox<dim> box = cell->bounding_box();
      Tensor<1, dim>         e;
      for (unsigned int d = 0; d < dim; ++d)
        e[d] = box.get_boundary_points().second[d] - box.get_boundary_points().first[d];
      return e;
    }



    /** The words of @p text (separated by white space). */
    std::set<std::string>
    words(const std::string &text)
    {
      std::istringstream    in(text);
      std::set<std::string> set;
      for (std::string word; in >> word;)
        set.insert(word);
      return set;
    }



    /**
     * The identifiers of the proper ancestors of the cells @p ids names. A CellId reads
     * "<coarse cell>_<number of child indices>:<child indices>", one digit per level.
     */
    std::set<std::string>
    ancestors(const std::set<std::string> &ids)
    {
      std::set<std::string> set;
      for (const auto &id : ids)
        {
          const auto underscore = id.find('_');
          const auto colon      = id.find(':');
          AssertThrow(underscore != std::string::npos && colon != std::string::npos,
                      ExcMessage("'" + id + "' is not a cell identifier"));
          const std::string coarse  = id.substr(0, underscore);
          const std::string indices = id.substr(colon + 1);
          for (std::size_t n = 0; n < indices.size(); ++n)
            set.insert(coarse + "_" + std::to_string(n) + ":" + indices.substr(0, n));
        }
      return set;
    }
  } // namespace



  template <int dim>
  SolidFollowingRefinement<dim>::SolidFollowingRefinement(
    const MeshAdaptationParameters &parameters,
    const DoFHandler<dim>          &dof_handler,
    const coupling::Kernel<dim>    &kernel)
    : parameters(parameters)
    , dof_handler(dof_handler)
    , kernel(kernel)
  {
    const MPI_Comm comm = dof_handler.get_communicator();
    base                = dof_handler.get_triangulation().n_global_levels() - 1;
    const double scale  = std::ldexp(1., -static_cast<int>(parameters.levels));
    for (unsigned int d = 0; d < dim; ++d)
      finest[d] = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto e = extent(cell);
          for (unsigned int d = 0; d < dim; ++d)
            finest[d] = std::min(finest[d], scale * e[d]);
        }
    for (unsigned int d = 0; d < dim; ++d)
      finest[d] = Utilities::MPI::min(finest[d], comm);
  }



  template <int dim>
  typename SolidFollowingRefinement<dim>::Flagged
  SolidFollowingRefinement<dim>::mark(const std::vector<BoundingBox<dim>> &solid_boxes) const
  {
    namespace bgi   = boost::geometry::index;
    const auto tree = pack_rtree(solid_boxes);
    // whether a box widened by the top level's reach and margin meets a solid cell
    // (less a round-off margin, so that a box that only touches a solid box does not count:
    // otherwise round-off in the positions decides, and a symmetric scene gets an
    // asymmetric mesh)
    const auto wanted = [&](const BoundingBox<dim> &box, const Tensor<1, dim> &widening) {
      auto [low, high] = box.get_boundary_points();
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double touch = 1e-10 * (high[d] - low[d]);
          low[d] -= widening[d] - touch;
          high[d] += widening[d] - touch;
        }
      return tree.qbegin(bgi::intersects(BoundingBox<dim>({low, high}))) != tree.qend();
    };
    Flagged flagged;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const unsigned int level = cell->level();
          const double       scale =
            std::ldexp(1., -static_cast<int>(top_level() - std::min(level, top_level())));
          // the region of the top level, and per level below it the band
          const Tensor<1, dim> top_widening =
            scale * (kernel.reach(cell) + parameters.margin * extent(cell));
          const auto widening = [&](const unsigned int wanted_level) {
            return top_widening +
                   (scale * parameters.level_band * (top_level() - wanted_level)) *
                     extent(cell);
          };
          cell->clear_refine_flag();
          cell->clear_coarsen_flag();
          if (level < top_level() && wanted(cell->bounding_box(), widening(level + 1)))
            {
              cell->set_refine_flag();
              flagged.refine = true;
            }
          // coarsened only when the parent is unwanted as a whole at this cell's level (then
          // so are all its children: its box is the union of theirs) and all of them are
          // active
          else if (level > base && !wanted(cell->parent()->bounding_box(), widening(level)))
            {
              bool siblings_active = true;
              for (unsigned int k = 0; k < cell->parent()->n_children(); ++k)
                siblings_active = siblings_active && cell->parent()->child(k)->is_active();
              if (siblings_active)
                {
                  cell->set_coarsen_flag();
                  flagged.coarsen = true;
                }
            }
        }
    return over_all_ranks(flagged);
  }



  template <int dim>
  typename SolidFollowingRefinement<dim>::Flagged
  SolidFollowingRefinement<dim>::over_all_ranks(const Flagged &local) const
  {
    const MPI_Comm comm = dof_handler.get_communicator();
    return {Utilities::MPI::logical_or(local.refine, comm),
            Utilities::MPI::logical_or(local.coarsen, comm)};
  }



  template <int dim>
  std::string
  SolidFollowingRefinement<dim>::mesh_record() const
  {
    std::vector<std::string> own;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        own.push_back(cell->id().to_string());
    std::vector<std::string> all;
    for (const auto &part : Utilities::MPI::all_gather(dof_handler.get_communicator(), own))
      all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end());
    std::string record;
    for (const auto &id : all)
      record += (record.empty() ? "" : " ") + id;
    return record;
  }



  template <int dim>
  typename SolidFollowingRefinement<dim>::Flagged
  SolidFollowingRefinement<dim>::mark_towards(const std::string &record) const
  {
    const auto recorded = words(record);
    const auto parents  = ancestors(recorded);
    Flagged    flagged;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->clear_refine_flag();
          cell->clear_coarsen_flag();
          const std::string id = cell->id().to_string();
          if (parents.count(id))
            {
              cell->set_refine_flag();
              flagged.refine = true;
            }
          else if (!recorded.count(id) && cell->level() > 0)
            {
              // a descendant of a recorded cell (or of none, if the record is of another
              // mesh: matches() tells)
              cell->set_coarsen_flag();
              flagged.coarsen = true;
            }
        }
    return over_all_ranks(flagged);
  }



  template <int dim>
  bool
  SolidFollowingRefinement<dim>::matches(const std::string &record) const
  {
    const auto     recorded = words(record);
    unsigned int   found    = 0;
    const MPI_Comm comm     = dof_handler.get_communicator();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && recorded.count(cell->id().to_string()))
        ++found;
    return Utilities::MPI::sum(found, comm) == recorded.size() &&
           dof_handler.get_triangulation().n_global_active_cells() == recorded.size();
  }



  template <int dim>
  bool
  SolidFollowingRefinement<dim>::regrid_due(const std::vector<Point<dim>> &points) const
  {
    if (remembered.size() != points.size())
      return true;
    for (unsigned int i = 0; i < points.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        if (std::abs(points[i][d] - remembered[i][d]) > parameters.regrid_fraction * finest[d])
          return true;
    return false;
  }



  template <int dim>
  void
  SolidFollowingRefinement<dim>::remember(const std::vector<Point<dim>> &points)
  {
    remembered = points;
  }



  template <int dim>
  std::vector<BoundingBox<dim>>
  current_cell_boxes(const solid::LagrangianSolid<dim> &solid)
  {
    std::vector<BoundingBox<dim>> boxes;
    boxes.reserve(solid.get_triangulation().n_active_cells());
    for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
      {
        std::vector<Point<dim>> vertices;
        for (const auto v : cell->vertex_indices())
          {
            Point<dim> x = cell->vertex(v);
            for (unsigned int c = 0; c < dim; ++c)
              x[c] += solid.displacement[cell->vertex_dof_index(v, c)];
            vertices.push_back(x);
          }
        boxes.emplace_back(vertices);
      }
    return boxes;
  }



  template class SolidFollowingRefinement<2>;
  template class SolidFollowingRefinement<3>;
  template std::vector<BoundingBox<2>>
  current_cell_boxes(const solid::LagrangianSolid<2> &);
  template std::vector<BoundingBox<3>>
  current_cell_boxes(const solid::LagrangianSolid<3> &);
} // namespace ifem
