#include <deal.II/base/mpi.h>

#include <ifem/base/collective.h>
#include <ifem/base/input_error.h>
#include <ifem/coupling/peskin_kernel.h>

#include <cmath>
#include <sstream>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    PeskinKernel<dim>::PeskinKernel(const unsigned int fluid_degree)
      : fluid_degree(fluid_degree)
    {
    }



    template <int dim>
    double
    PeskinKernel<dim>::phi(const double r)
    {
      const double s = std::abs(r);
      if (s < 1)
        return (3 - 2 * s + std::sqrt(1 + 4 * s - 4 * s * s)) / 8;
      if (s < 2)
        return (5 - 2 * s - std::sqrt(std::max(0., -7 + 12 * s - 4 * s * s))) / 8;
      return 0;
    }



    template <int dim>
    void
    PeskinKernel<dim>::check_mesh(const DoFHandler<dim> &dof_handler) const
    {
      // every cell an axis-aligned box of the same size: its vertices are the corners of
      // its bounding box, and the extents agree over all cells of all ranks
      const MPI_Comm comm = dof_handler.get_communicator();
      Tensor<1, dim> extent;
      std::string    problem;
      double         lowest[dim];
      for (unsigned int d = 0; d < dim; ++d)
        lowest[d] = std::numeric_limits<double>::max();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && problem.empty())
          {
            const Point<dim>     p0 = cell->vertex(0);
            const Point<dim>     p1 = cell->vertex(GeometryInfo<dim>::vertices_per_cell - 1);
            const Tensor<1, dim> e  = p1 - p0;
            for (const unsigned int v : cell->vertex_indices())
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const double expected = (v & (1u << d)) ? p1[d] : p0[d];
                  if (std::abs(cell->vertex(v)[d] - expected) > 1e-10 * e.norm())
                    {
                      std::ostringstream message;
                      message << "the cell at (" << cell->center()
                              << ") is not an axis-aligned rectangle";
                      problem = message.str();
                    }
                }
            if (extent.norm() == 0)
              extent = e;
            else if ((extent - e).norm() > 1e-10 * e.norm())
              {
                std::ostringstream message;
                message << "the cell at (" << cell->center() << ") has size (" << e
                        << "), another (" << extent << ")";
                problem = message.str();
              }
            for (unsigned int d = 0; d < dim; ++d)
              lowest[d] = std::min(lowest[d], p0[d]);
          }
      // the same extents on every rank
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double e_max = Utilities::MPI::max(extent[d], comm);
          const double e_min = Utilities::MPI::min(extent[d] > 0 ? extent[d] : e_max, comm);
          if (problem.empty() && e_max - e_min > 1e-10 * e_max)
            problem = "the cells of different ranks have different sizes";
          spacing[d] = e_max / fluid_degree;
          origin[d]  = Utilities::MPI::min(lowest[d], comm);
        }
      throw_on_all_ranks_if_any<InputError>(
        problem.empty() ? problem :
                          "Coupling/Kernel = peskin needs a uniform Cartesian fluid grid (use "
                          "rkpm or fe on other meshes): " +
                            problem,
        comm);
    }



    template <int dim>
    Tensor<1, dim>
    PeskinKernel<dim>::reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      Tensor<1, dim> r;
      for (unsigned int d = 0; d < dim; ++d)
        r[d] =
          2 * (cell->vertex(GeometryInfo<dim>::vertices_per_cell - 1)[d] - cell->vertex(0)[d]) /
          fluid_degree;
      return r;
    }



    template <int dim>
    void
    PeskinKernel<dim>::check_nodes(const FluidNodes<dim> &nodes) const
    {
      for (unsigned int n = 0; n < nodes.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double r = (nodes.positions[n][d] - origin[d]) / spacing[d];
            if (std::abs(r - std::round(r)) > 1e-8)
              {
                std::ostringstream message;
                message << "Coupling/Kernel = peskin needs the fluid velocity nodes on a "
                           "uniform lattice: the node at ("
                        << nodes.positions[n] << ") is not (a curved mapping?)";
                throw InputError(message.str());
              }
          }
    }



    template <int dim>
    void
    PeskinKernel<dim>::weights(const PointInCell<dim>                       &point,
                               const FluidNodes<dim>                        &nodes,
                               std::vector<std::pair<unsigned int, double>> &row) const
    {
      for (const unsigned int J : nodes.candidates(point.cell->active_cell_index()))
        {
          double w = 1;
          for (unsigned int d = 0; d < dim && w != 0; ++d)
            w *= phi((point.x[d] - nodes.positions[J][d]) / spacing[d]);
          if (w != 0)
            row.emplace_back(J, w);
        }
    }



    template class PeskinKernel<2>;
    template class PeskinKernel<3>;
  } // namespace coupling
} // namespace ifem
