// The coupling kernels on fixed fluid meshes (Q2/Q1 Taylor-Hood DoFs, MappingQ2), in 2D and
// 3D:
// - RKPM reproduces constants and linear fields to round-off on a uniform, a graded, a
//   randomly distorted and a curved mesh; so does the FE kernel; Peskin on a uniform grid
//   (away from the walls);
// - Peskin's 4-point function: sum phi = 1, even and odd sums 1/2, first moment 0,
//   sum phi^2 = 3/8;
// - adjointness: |sum_I F_I . v_I - b . v| / (|F| |v|) for random F and v, every kernel;
// - the interpolation error of sin(2x) cos(3y) (sin(2x) cos(3y) cos(z) in 3D) under
//   refinement, with its rate, for every kernel;
// - Peskin on a non-uniform mesh and RKPM with too small a support: the errors.
// Errors are printed with 1 digit and compared with an absolute tolerance of 1e-12 (so each
// must stay below 1e-12), except the FE kernel's linear-field error (see below).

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
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/coupling/fe_kernel.h>
#include <ifem/coupling/peskin_kernel.h>
#include <ifem/coupling/rkpm_kernel.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  using test::one_digit;

  /** A vector field of the fluid's dim + 1 components (pressure 0). */
  template <int dim>
  class Field : public Function<dim>
  {
  public:
    Field(const std::function<double(const Point<dim> &, unsigned int)> &f)
      : Function<dim>(dim + 1)
      , f(f)
    {
    }
    double
    value(const Point<dim> &p, const unsigned int c) const override
    {
      return c < dim ? f(p, c) : 0.;
    }

  private:
    std::function<double(const Point<dim> &, unsigned int)> f;
  };

  template <int dim>
  struct Fluid
  {
    parallel::distributed::Triangulation<dim> tria{MPI_COMM_WORLD};
    FESystem<dim>                             fe{FE_Q<dim>(2), dim, FE_Q<dim>(1), 1};
    DoFHandler<dim>                           dof_handler{tria};
    MappingQ<dim>                             mapping{2};

    void
    distribute()
    {
      dof_handler.distribute_dofs(fe);
    }

    TrilinosWrappers::MPI::Vector
    interpolate(const std::function<double(const Point<dim> &, unsigned int)> &f) const
    {
      TrilinosWrappers::MPI::Vector v(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
      VectorTools::interpolate(mapping, dof_handler, Field<dim>(f), v);
      return v;
    }
  };

  template <int dim>
  std::unique_ptr<coupling::Kernel<dim>>
  make_kernel(const std::string &name, const Fluid<dim> &fluid)
  {
    coupling::CouplingParameters parameters;
    parameters.kernel   = name;
    parameters.dilation = 2.0;
    return coupling::create_kernel<dim>(parameters, fluid.fe.base_element(0));
  }

  /** Pseudo-random points in the box [lo, hi] (fixed seed). */
  template <int dim>
  std::vector<Point<dim>>
  random_points(const unsigned int n, const Point<dim> &lo, const Point<dim> &hi)
  {
    std::mt19937            generator(42);
    std::vector<Point<dim>> points(n);
    for (auto &p : points)
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = lo[d] + (hi[d] - lo[d]) * (generator() / double(generator.max()));
    return points;
  }

  /** max |v_I - f(x_I)| over the points for the interpolated field f. */
  template <int dim>
  double
  interpolation_error(const Fluid<dim>                                              &fluid,
                      coupling::CouplingOperator<dim>                               &op,
                      const std::vector<Point<dim>>                                 &points,
                      const std::function<double(const Point<dim> &, unsigned int)> &f)
  {
    Vector<double> v;
    op.interpolate(fluid.interpolate(f), v);
    double error = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      for (unsigned int c = 0; c < dim; ++c)
        error = std::max(error, std::abs(v[dim * i + c] - f(points[i], c)));
    return error;
  }

  template <int dim>
  void
  reproduction(const std::string &mesh, const std::string &kernel_name)
  {
    Fluid<dim> fluid;
    Point<dim> lo, hi;
    for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = 0.05;
        hi[d] = 0.95;
      }
    if (mesh == "curved")
      {
        if (dim == 2)
          {
            // the DFG channel: points in the region behind the cylinder
            GridGenerator::channel_with_cylinder(fluid.tria, 0.03, 2, 2.0, true);
            lo[0] = 0.3;
            hi[0] = 2.1;
            lo[1] = 0.02;
            hi[1] = 0.39;
          }
        else
          {
            GridGenerator::hyper_ball(fluid.tria);
            fluid.tria.refine_global(1);
            for (unsigned int d = 0; d < dim; ++d)
              {
                lo[d] = -0.5;
                hi[d] = 0.5;
              }
          }
      }
    else
      {
        GridGenerator::subdivided_hyper_cube(fluid.tria, dim == 2 ? 8 : 4, 0, 1);
        if (kernel_name == "peskin")
          for (unsigned int d = 0; d < dim; ++d)
            {
              // two node spacings from the walls: the whole support inside the box
              lo[d] = dim == 2 ? 0.13 : 0.26;
              hi[d] = 1 - lo[d];
            }
        if (mesh == "graded")
          GridTools::transform(
            [](const Point<dim> &p) {
              Point<dim> q;
              for (unsigned int d = 0; d < dim; ++d)
                q[d] = 0.3 * p[d] + 0.7 * p[d] * p[d];
              return q;
            },
            fluid.tria);
        if (mesh == "distorted")
          GridTools::distort_random(0.25, fluid.tria, true, 7);
      }
    fluid.distribute();
    coupling::CouplingOperator<dim> op(fluid.dof_handler,
                                       fluid.mapping,
                                       make_kernel<dim>(kernel_name, fluid));
    const auto                      points = random_points<dim>(dim == 2 ? 400 : 200, lo, hi);
    op.reinit(points);
    const double linear =
      interpolation_error<dim>(fluid, op, points, [](const Point<dim> &p, unsigned int c) {
        double v = 0.3 + c;
        for (unsigned int d = 0; d < dim; ++d)
          v += (0.7 + 0.2 * c - 0.3 * d) * p[d];
        return v;
      });
    std::cout << dim << "d " << std::setw(9) << mesh << " " << std::setw(6) << kernel_name
              << ": max |sum phi - 1| = " << one_digit(op.max_row_sum_error());
    // the FE kernel evaluates the shape functions at the particle's reference location,
    // which the mapping's Newton inversion gives to about 1e-12 on a curved or distorted
    // cell: its figure is a bound, not a value
    if (kernel_name == "fe")
      std::cout << ", linear field error < 1e-11: " << (linear < 1e-11 ? "yes" : "no");
    else
      std::cout << ", linear field error = " << one_digit(linear);
    std::cout << std::endl;
  }

  template <int dim>
  void
  adjointness(const std::string &kernel_name)
  {
    Fluid<dim> fluid;
    GridGenerator::subdivided_hyper_cube(fluid.tria, dim == 2 ? 8 : 4, 0, 1);
    fluid.distribute();
    coupling::CouplingOperator<dim> op(fluid.dof_handler,
                                       fluid.mapping,
                                       make_kernel<dim>(kernel_name, fluid));
    Point<dim>                      lo, hi;
    for (unsigned int d = 0; d < dim; ++d)
      hi[d] = 1;
    const auto points = random_points<dim>(300, lo, hi);
    op.reinit(points);
    std::mt19937   generator(3);
    Vector<double> F(dim * points.size());
    for (auto &f : F)
      f = generator() / double(generator.max()) - 0.5;
    TrilinosWrappers::MPI::Vector v(fluid.dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
    for (const auto i : fluid.dof_handler.locally_owned_dofs())
      v[i] = std::sin(1.3 * i); // any values; the pressure DoFs are never touched
    v.compress(VectorOperation::insert);
    Vector<double> v_solid;
    op.interpolate(v, v_solid);
    TrilinosWrappers::MPI::Vector b(v);
    b = 0;
    op.spread(F, b);
    const double solid_power = F * v_solid;
    const double fluid_power = b * v;
    std::cout << dim << "d adjointness " << std::setw(6) << kernel_name
              << ": |F.v_I - b.v| / (|F| |v|) = "
              << one_digit(std::abs(solid_power - fluid_power) / (F.l2_norm() * v.l2_norm()))
              << std::endl;
  }

  template <int dim>
  void
  convergence(const std::string &kernel_name)
  {
    auto f = [](const Point<dim> &p, unsigned int c) {
      double v = std::sin(2 * p[0]) * std::cos(3 * p[1]) * (dim == 3 ? std::cos(p[2]) : 1.);
      return c == 0 ? v : 0.5 * v;
    };
    Point<dim> lo, hi;
    for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = 0.2;
        hi[d] = 0.8;
      }
    const auto points = random_points<dim>(200, lo, hi);
    std::cout << dim << "d " << std::setw(6) << kernel_name << " interpolation error:";
    double previous = 0;
    for (unsigned int level = 2; level < (dim == 2 ? 6u : 5u); ++level)
      {
        Fluid<dim> fluid;
        GridGenerator::hyper_cube(fluid.tria, 0, 1);
        fluid.tria.refine_global(level);
        fluid.distribute();
        coupling::CouplingOperator<dim> op(fluid.dof_handler,
                                           fluid.mapping,
                                           make_kernel<dim>(kernel_name, fluid));
        op.reinit(points);
        const double error = interpolation_error<dim>(fluid, op, points, f);
        std::cout << "  " << std::setprecision(3) << std::scientific << error;
        if (previous > 0)
          std::cout << " (rate " << std::fixed << std::setprecision(1)
                    << std::log2(previous / error) << ")";
        previous = error;
      }
    std::cout << std::defaultfloat << std::endl;
  }

  void
  peskin_sums()
  {
    double sum_error = 0, even_error = 0, odd_error = 0, moment = 0, square_error = 0;
    for (unsigned int k = 0; k < 101; ++k)
      {
        const double r   = k / 100.;
        double       sum = 0, even = 0, odd = 0, first = 0, square = 0;
        for (int j = -4; j <= 4; ++j)
          {
            const double p = coupling::PeskinKernel<2>::phi(r - j);
            sum += p;
            (j % 2 == 0 ? even : odd) += p;
            first += (r - j) * p;
            square += p * p;
          }
        sum_error    = std::max(sum_error, std::abs(sum - 1));
        even_error   = std::max(even_error, std::abs(even - 0.5));
        odd_error    = std::max(odd_error, std::abs(odd - 0.5));
        moment       = std::max(moment, std::abs(first));
        square_error = std::max(square_error, std::abs(square - 3. / 8.));
      }
    std::cout << "Peskin 4-point, 101 shifts: |sum - 1| = " << one_digit(sum_error)
              << ", |even - 1/2| = " << one_digit(even_error)
              << ", |odd - 1/2| = " << one_digit(odd_error)
              << ", |first moment| = " << one_digit(moment)
              << ", |sum phi^2 - 3/8| = " << one_digit(square_error) << std::endl;
  }

  void
  errors()
  {
    {
      Fluid<2> fluid;
      GridGenerator::subdivided_hyper_cube(fluid.tria, 8, 0, 1);
      GridTools::distort_random(0.2, fluid.tria, true, 7);
      fluid.distribute();
      try
        {
          coupling::CouplingOperator<2> op(fluid.dof_handler,
                                           fluid.mapping,
                                           make_kernel<2>("peskin", fluid));
          std::cout << "peskin on a distorted mesh: no error (wrong)" << std::endl;
        }
      catch (const InputError &e)
        {
          std::cout << "peskin on a distorted mesh: " << e.what() << std::endl;
        }
    }
    {
      Fluid<2> fluid;
      GridGenerator::subdivided_hyper_cube(fluid.tria, 8, 0, 1);
      fluid.distribute();
      coupling::CouplingOperator<2> op(fluid.dof_handler,
                                       fluid.mapping,
                                       std::make_unique<coupling::RKPMKernel<2>>(0.6, 2));
      try
        {
          op.reinit({Point<2>(0.5, 0.5), Point<2>(0.001, 0.52)});
          std::cout << "rkpm with a = 0.6 spacings: no error (wrong)" << std::endl;
        }
      catch (const RunAborted &e)
        {
          std::cout << "rkpm with a = 0.6 spacings: " << e.what() << std::endl;
        }
    }
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string mesh : {"uniform", "graded", "distorted", "curved"})
    for (const std::string kernel : {"rkpm", "fe"})
      {
        reproduction<2>(mesh, kernel);
        reproduction<3>(mesh, kernel);
      }
  reproduction<2>("uniform", "peskin");
  reproduction<3>("uniform", "peskin");
  peskin_sums();
  for (const std::string kernel : {"rkpm", "peskin", "fe"})
    {
      adjointness<2>(kernel);
      adjointness<3>(kernel);
    }
  for (const std::string kernel : {"rkpm", "peskin", "fe"})
    {
      convergence<2>(kernel);
      convergence<3>(kernel);
    }
  errors();
}
