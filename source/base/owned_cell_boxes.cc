#include <deal.II/base/mpi.h>

#include <ifem/base/owned_cell_boxes.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace ifem
{
  template <int dim>
  std::vector<BoundingBox<dim>>
  owned_cell_boxes(const Triangulation<dim> &tria, const unsigned int n_bins)
  {
    const MPI_Comm comm = tria.get_communicator();

    // the global box of the mesh (its vertices: every cell lies in it)
    std::array<double, dim> lower, upper;
    lower.fill(std::numeric_limits<double>::max());
    upper.fill(std::numeric_limits<double>::lowest());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto box = cell->bounding_box();
          for (unsigned int d = 0; d < dim; ++d)
            {
              lower[d] = std::min(lower[d], box.get_boundary_points().first[d]);
              upper[d] = std::max(upper[d], box.get_boundary_points().second[d]);
            }
        }
    for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = Utilities::MPI::min(lower[d], comm);
        upper[d] = Utilities::MPI::max(upper[d], comm);
      }

    // bins of about equal side: n_d proportional to the extent, prod n_d ~ n_bins
    double volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      volume *= std::max(upper[d] - lower[d], 1e-300);
    const double                  side = std::pow(volume / std::max(1u, n_bins), 1.0 / dim);
    std::array<unsigned int, dim> n;
    for (unsigned int d = 0; d < dim; ++d)
      n[d] = std::max(1u, static_cast<unsigned int>(std::lround((upper[d] - lower[d]) / side)));

    std::map<unsigned int, BoundingBox<dim>> bins;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto   box    = cell->bounding_box();
          const auto   centre = box.center();
          unsigned int index  = 0;
          for (int d = dim - 1; d >= 0; --d)
            {
              const double s = (centre[d] - lower[d]) / (upper[d] - lower[d]);
              const auto   i =
                std::min(n[d] - 1,
                         static_cast<unsigned int>(std::max(0.0, std::floor(s * n[d]))));
              index = index * n[d] + i;
            }
          const auto it = bins.find(index);
          if (it == bins.end())
            bins.emplace(index, box);
          else
            it->second.merge_with(box);
        }

    std::vector<BoundingBox<dim>> boxes;
    boxes.reserve(bins.size());
    for (const auto &[index, box] : bins)
      boxes.push_back(box);
    return boxes;
  }



  template std::vector<BoundingBox<2>>
  owned_cell_boxes(const Triangulation<2> &, const unsigned int);
  template std::vector<BoundingBox<3>>
  owned_cell_boxes(const Triangulation<3> &, const unsigned int);
} // namespace ifem
