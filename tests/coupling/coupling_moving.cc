// A cloud of solid points moving through a graded 2D fluid mesh (and, with mpirun -np 2,
// across the boundary between the ranks' subdomains): every step the particles are moved
// and re-sorted and Phi rebuilt. Printed per step for the RKPM and the FE kernel: the
// largest |row sum - 1| (1 digit, must stay below 1e-12) and the sum of the interpolated
// values of a smooth field (12 digits: the same with 1 and 2 ranks). Then the adjointness of
// spread and interpolate (with the spread contributions of one rank's particles to the other
// rank's DoFs), the particles as VTU, and a point moved out of the fluid box: the run stops
// naming it.

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/fe_kernel.h>
#include <ifem/coupling/rkpm_kernel.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  class Field : public Function<2>
  {
  public:
    Field()
      : Function<2>(3)
    {
    }
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? std::sin(2 * p[0]) * std::cos(3 * p[1]) :
                      (c == 1 ? std::cos(p[0] + p[1]) : 0.);
    }
  };

  using test::one_digit;

  /** 200 points on a ring, rotated by @p angle about its centre, which moves with @p s. */
  std::vector<Point<2>>
  cloud(const double s)
  {
    std::vector<Point<2>> points;
    const Point<2>        centre(0.5 + 1.0 * s, 0.5);
    for (unsigned int i = 0; i < 200; ++i)
      {
        const double theta = 2 * M_PI * i / 200 + 3 * s;
        const double r     = 0.2 + 0.05 * std::sin(5 * theta);
        points.emplace_back(centre[0] + r * std::cos(theta), centre[1] + r * std::sin(theta));
      }
    return points;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                       root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(tria, {16, 8}, Point<2>(0, 0), Point<2>(2, 1));
  GridTools::transform(
    [](const Point<2> &p) {
      return Point<2>(p[0] + 0.1 * std::sin(M_PI * p[0]), 0.4 * p[1] + 0.6 * p[1] * p[1]);
    },
    tria);
  FESystem<2>   fe(FE_Q<2>(2), 2, FE_Q<2>(1), 1);
  DoFHandler<2> dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  MappingQ<2>                   mapping(2);
  TrilinosWrappers::MPI::Vector v(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
  VectorTools::interpolate(mapping, dof_handler, Field(), v);

  for (const std::string name : {"rkpm", "fe"})
    {
      std::unique_ptr<coupling::Kernel<2>> kernel;
      if (name == "rkpm")
        kernel = std::make_unique<coupling::RKPMKernel<2>>(2.0, 2);
      else
        kernel = std::make_unique<coupling::FEKernel<2>>(fe.base_element(0));
      coupling::CouplingOperator<2> op(dof_handler, mapping, std::move(kernel));
      op.reinit(cloud(0));
      double worst = op.max_row_sum_error();
      for (unsigned int step = 0; step <= 20; ++step)
        {
          if (step > 0)
            op.move(cloud(step / 20.));
          const double row_sum_error = op.max_row_sum_error(); // collective
          worst                      = std::max(worst, row_sum_error);
          Vector<double> values;
          op.interpolate(v, values);
          double sum = 0;
          for (const double x : values)
            sum += x;
          if (root && step % 5 == 0)
            std::cout << name << " step " << std::setw(2) << step
                      << ": max |row sum - 1| = " << one_digit(row_sum_error)
                      << ", sum of interpolated values = " << std::setprecision(12) << sum
                      << std::endl;
        }
      // the particles with their interpolated velocity and a force, as VTU/PVTU + PVD
      {
        Vector<double> values, force(2 * op.n_points());
        op.interpolate(v, values);
        for (unsigned int i = 0; i < force.size(); ++i)
          force[i] = -values[i];
        io::OutputSeries series(".", name + "_particles", MPI_COMM_WORLD);
        op.write_particles(series, 1.0, values, force);
        std::ifstream pvd(name + "_particles.pvd");
        if (root)
          std::cout << name << ": particles written to " << name
                    << "_particles.pvd: " << (pvd.good() ? "yes" : "no") << std::endl;
      }
      // spreading is the transpose of interpolation across ranks too: sum F.v_I = b.v
      {
        Vector<double> values, force(2 * op.n_points());
        op.interpolate(v, values);
        for (unsigned int i = 0; i < force.size(); ++i)
          force[i] = std::cos(0.7 * i);
        TrilinosWrappers::MPI::Vector b(v);
        b = 0;
        op.spread(force, b);
        const double solid_power = force * values;
        const double fluid_power = b * v;                         // collective
        const double norms       = force.l2_norm() * v.l2_norm(); // collective
        if (root)
          std::cout << name << ": |F.v_I - b.v| / (|F| |v|) = "
                    << one_digit(std::abs(solid_power - fluid_power) / norms) << std::endl;
      }
      const auto nonzeros = op.n_nonzeros(); // collective
      if (root)
        std::cout << name << ": max |row sum - 1| over 21 positions = " << one_digit(worst)
                  << ", " << nonzeros << " nonzeros in Phi" << std::endl;

      auto outside = cloud(1.);
      outside[17]  = Point<2>(2.3, 0.5);
      try
        {
          op.move(outside);
          if (root)
            std::cout << name << ": a point outside: no error (wrong)" << std::endl;
        }
      catch (const RunAborted &e)
        {
          if (root)
            std::cout << name << ": " << e.what() << std::endl;
        }
    }
}
