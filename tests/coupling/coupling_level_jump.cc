// The RKPM kernel on a fluid mesh with a refinement level jump (cells of size h left of
// x = 1/2, 2h right of it), with the dilation taken per cell and as a continuous field
// (FluidNodes' ReachField):
// - linear reproduction, sum phi_J = 1 and sum phi_J x_J = x, to round-off for points on
//   both sides and on the jump itself, either way (the theory: the moment matrix is formed
//   with the point's own dilation, whatever it is);
// - continuity: the largest change of any phi_J between the points x* - eps and x* + eps
//   on either side of the jump (eps = 1e-9 h), and the largest slope |d phi_J / dx| h along
//   a path of points that crosses the jump in steps of h/64. Per cell, phi jumps by O(1)
//   there (the support halves); continuous, the change is O(eps / h) and the slope stays of
//   the order it has elsewhere on the path (compared with the slope on the uniform part).
// The reproduction errors are printed with 1 digit (absolute tolerance 1e-12: each must
// stay below it); the continuity lines print yes/no against the stated bounds, with the
// per-cell jump as a regression value (1 digit, relative 1e-3 of numdiff never matters).

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/rkpm_kernel.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  using test::one_digit;

  template <int dim>
  struct LevelJump
  {
    parallel::distributed::Triangulation<dim> tria{MPI_COMM_WORLD};
    FESystem<dim>                             fe{FE_Q<dim>(2), dim, FE_Q<dim>(1), 1};
    DoFHandler<dim>                           dof_handler{tria};
    MappingQ<dim>                             mapping{1};
    double                                    h; ///< the fine cells' size

    LevelJump()
    {
      GridGenerator::hyper_cube(tria, 0, 1);
      tria.refine_global(dim == 2 ? 3 : 2);
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned() && cell->center()[0] < 0.5)
          cell->set_refine_flag();
      tria.execute_coarsening_and_refinement();
      h = 1. / (dim == 2 ? 16 : 8);
      dof_handler.distribute_dofs(fe);
    }
  };

  /** The rows of Phi of all points, gathered: point -> (node position key -> phi). */
  template <int dim>
  std::vector<std::map<std::vector<double>, double>>
  gathered_rows(const coupling::CouplingOperator<dim> &op)
  {
    // nodes are keyed by their position (exact: every rank computes or receives the same
    // doubles); a Q2 node of a coarse edge and the hanging vertex of the fine cells share
    // a position, and their weights are summed
    std::vector<std::pair<unsigned int, std::vector<double>>> local;
    const auto                                               &nodes = op.get_nodes();
    for (unsigned int r = 0; r < op.n_local_rows(); ++r)
      {
        std::vector<double> row;
        for (const auto &[J, phi] : op.local_row(r))
          {
            for (unsigned int d = 0; d < dim; ++d)
              row.push_back(nodes.positions[J][d]);
            row.push_back(phi);
          }
        local.emplace_back(op.local_row_point(r), row);
      }
    std::vector<std::map<std::vector<double>, double>> rows(op.n_points());
    for (const auto &rank_rows : Utilities::MPI::all_gather(MPI_COMM_WORLD, local))
      for (const auto &[point, row] : rank_rows)
        for (std::size_t k = 0; k < row.size(); k += dim + 1)
          {
            const std::vector<double> key(row.begin() + k, row.begin() + k + dim);
            rows[point][key] += row[k + dim];
          }
    return rows;
  }

  /** max_J |phi_J(a) - phi_J(b)| for two rows. */
  double
  row_difference(const std::map<std::vector<double>, double> &a,
                 const std::map<std::vector<double>, double> &b)
  {
    double difference = 0;
    for (const auto &[key, phi] : a)
      {
        const auto it = b.find(key);
        difference    = std::max(difference, std::abs(phi - (it == b.end() ? 0 : it->second)));
      }
    for (const auto &[key, phi] : b)
      if (a.find(key) == a.end())
        difference = std::max(difference, std::abs(phi));
    return difference;
  }

  template <int dim>
  void
  check(const coupling::ReachField field, const std::string &label)
  {
    ConditionalOStream pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
    LevelJump<dim>     mesh;
    const double       h = mesh.h;
    coupling::CouplingOperator<dim> op(mesh.dof_handler,
                                       mesh.mapping,
                                       std::make_unique<coupling::RKPMKernel<dim>>(2.0,
                                                                                   2,
                                                                                   field));

    // a path across the jump at x = 1/2, off the mesh lines in the other directions
    Point<dim> base;
    for (unsigned int d = 1; d < dim; ++d)
      base[d] = 0.4321;
    std::vector<Point<dim>> points;
    const unsigned int      n_path = 4 * 64; // x from 1/2 - 2h to 1/2 + 2h
    for (unsigned int k = 0; k <= n_path; ++k)
      {
        Point<dim> p = base;
        p[0]         = 0.5 - 2 * h + 4 * h * k / n_path;
        points.push_back(p);
      }
    const double eps = 1e-9 * h;
    for (const double side : {-1., 1.})
      {
        Point<dim> p = base;
        p[0]         = 0.5 + side * eps;
        points.push_back(p);
      }
    op.reinit(points);

    // reproduction of 1 and x
    const auto rows     = gathered_rows(op);
    double     constant = 0, linear = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        double              sum = 0;
        std::vector<double> first(dim, 0.);
        for (const auto &[key, phi] : rows[i])
          {
            sum += phi;
            for (unsigned int d = 0; d < dim; ++d)
              first[d] += phi * key[d];
          }
        constant = std::max(constant, std::abs(sum - 1));
        for (unsigned int d = 0; d < dim; ++d)
          linear = std::max(linear, std::abs(first[d] - points[i][d]));
      }
    pcout << dim << "d " << label << ": |sum phi - 1| " << one_digit(constant)
          << ", |sum phi x_J - x| " << one_digit(linear) << "\n";

    // continuity across the jump, and the slope along the path
    const double jump          = row_difference(rows[n_path + 1], rows[n_path + 2]);
    double       slope_uniform = 0, slope_max = 0;
    for (unsigned int k = 0; k < n_path; ++k)
      {
        const double slope = row_difference(rows[k], rows[k + 1]) / (4. / n_path);
        slope_max          = std::max(slope_max, slope);
        if (points[k + 1][0] < 0.5 - 1.5 * h) // the fine side, away from the jump
          slope_uniform = std::max(slope_uniform, slope);
      }
    pcout << dim << "d " << label << ": phi jump across the level boundary " << one_digit(jump)
          << ", below 1e-6: " << (jump < 1e-6 ? "yes" : "no") << "\n";
    pcout << dim << "d " << label
          << ": largest slope |dphi/dx| h on the path within 4x that on the fine side: "
          << (slope_max < 4 * slope_uniform ? "yes" : "no") << "\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check<2>(coupling::ReachField::per_cell, "per cell");
  check<2>(coupling::ReachField::continuous, "continuous");
  check<3>(coupling::ReachField::per_cell, "per cell");
  check<3>(coupling::ReachField::continuous, "continuous");
}
