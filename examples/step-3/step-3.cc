/* ifem tutorial step-3: the delta functions between a solid's points and a fluid mesh, on a
 * particle handler: RKPM (the paper's Eqs. 17-22), Peskin's 4-point function and the FE
 * kernel, their reproduction on a distorted mesh, and interpolation and spreading as
 * transposes.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-3`.
 */

// @sect3{Include files}
//
// The fluid's side is only a mesh with the Taylor-Hood DoFs on it: no flow is solved in
// this step. The coupling module gives the kernels (created from their parameters) and the
// CouplingOperator, which keeps the solid's points as the particles of a deal.II
// Particles::ParticleHandler on the fluid mesh and holds the sparse map Phi.
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/coupling_parameters.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace Step3
{
  using namespace dealii;

  // @sect3{A velocity field on the fluid's DoFs}
  //
  // A Function of the fluid's three components (u, v, p), the velocity given by a lambda
  // and the pressure zero: what VectorTools::interpolate() needs to put a known field onto
  // the Taylor-Hood DoFs.
  class VelocityField : public Function<2>
  {
  public:
    explicit VelocityField(std::function<Tensor<1, 2>(const Point<2> &)> f)
      : Function<2>(3)
      , f(std::move(f))
    {
    }

    double
    value(const Point<2> &p, const unsigned int component) const override
    {
      return component < 2 ? f(p)[component] : 0.;
    }

  private:
    std::function<Tensor<1, 2>(const Point<2> &)> f;
  };

  // @sect3{The fluid mesh}
  //
  // The unit square in 16 x 16 cells, either as it is or with its interior vertices moved
  // at random by up to a quarter of the cell size (deal.II's GridTools::distort_random,
  // with a fixed seed): the nonuniform grid on which the paper's RKPM kernel is meant to
  // stay consistent. Q2 velocity and Q1 pressure, and a degree-2 mapping, as the fluid
  // solver has them.
  struct FluidMesh
  {
    explicit FluidMesh(const bool distorted)
    {
      GridGenerator::subdivided_hyper_cube(triangulation, 16, 0, 1);
      if (distorted)
        GridTools::distort_random(0.25, triangulation, true, 7);
      dof_handler.distribute_dofs(fe);
    }

    /** The velocity field @p f on the fluid's DoFs (pressure zero). */
    TrilinosWrappers::MPI::Vector
    interpolate(const std::function<Tensor<1, 2>(const Point<2> &)> &f) const
    {
      TrilinosWrappers::MPI::Vector v(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
      VectorTools::interpolate(mapping, dof_handler, VelocityField(f), v);
      return v;
    }

    parallel::distributed::Triangulation<2> triangulation{MPI_COMM_WORLD};
    FESystem<2>                             fe{FE_Q<2>(2), 2, FE_Q<2>(1), 1};
    DoFHandler<2>                           dof_handler{triangulation};
    MappingQ<2>                             mapping{2};
  };

  // @sect3{The solid's points}
  //
  // The nodes of a disk of radius 0.2 centred at (0.5, 0.5), deal.II's hyper_ball refined
  // three times (the vertices of its 320 cells, 337 points): in an IFEM step these are
  // what the fluid's velocity is interpolated to and what the interaction force is spread
  // from. Nothing here needs the disk's cells.
  std::vector<Point<2>>
  disk_points()
  {
    Triangulation<2> disk;
    GridGenerator::hyper_ball(disk, Point<2>(0.5, 0.5), 0.2);
    disk.refine_global(3);
    return disk.get_vertices();
  }

  // @sect3{Printing and the picture}
  //
  // A round-off figure is printed with one digit: its order of magnitude is what the
  // program shows (and what the test's tolerance bounds).
  std::string
  one_digit(const double x)
  {
    std::ostringstream s;
    s << std::scientific << std::setprecision(0) << x;
    return s.str();
  }

  // The kernel of one point as the fluid sees it: a unit force F = (1, 0) at the solid
  // point nearest to (0.55, 0.52) spread onto the fluid, b = Phi^T F, whose x-components
  // are phi_J(x_I) at the nodes J of its support. Drawn as SVG: the fluid cells around the
  // point (their straight edges), a disk at each node of area proportional to |phi_J|, red
  // where it is positive and blue where it is negative, and the point as a cross.
  void
  draw_kernel(const FluidMesh                           &fluid,
              const ifem::coupling::CouplingOperator<2> &op,
              const std::vector<Point<2>>               &points,
              const std::string                         &name)
  {
    unsigned int I = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      if (points[i].distance(Point<2>(0.55, 0.52)) < points[I].distance(Point<2>(0.55, 0.52)))
        I = i;
    Vector<double> F(2 * points.size());
    F[2 * I] = 1;
    TrilinosWrappers::MPI::Vector b(fluid.dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
    op.spread(F, b);

    const Point<2> x      = points[I];
    const double   window = 0.16, size = 400;
    const auto     px = [&](const Point<2> &p) {
      return std::make_pair(size * (p[0] - x[0] + window) / (2 * window),
                            size * (x[1] + window - p[1]) / (2 * window));
    };
    std::ofstream svg("step-3-" + name + ".svg");
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size << "\" height=\""
        << size + 24 << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    for (const auto &cell : fluid.triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          const auto [x0, y0] = px(cell->face(f)->vertex(0));
          const auto [x1, y1] = px(cell->face(f)->vertex(1));
          svg << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y1
              << "\" stroke=\"#bbbbbb\" stroke-width=\"1\"/>\n";
        }
    const auto &nodes = op.get_nodes();
    for (unsigned int J = 0; J < nodes.size(); ++J)
      {
        const double phi = b[nodes.dofs[J][0]];
        if (phi == 0)
          continue;
        const auto [cx, cy] = px(nodes.positions[J]);
        svg << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\""
            << 40 * std::sqrt(std::abs(phi)) << "\" fill=\""
            << (phi > 0 ? "#d62728" : "#1f77b4") << "\" fill-opacity=\"0.8\"/>\n";
      }
    const auto [cx, cy] = px(x);
    svg << "<path d=\"M " << cx - 6 << ' ' << cy - 6 << " L " << cx + 6 << ' ' << cy + 6
        << " M " << cx - 6 << ' ' << cy + 6 << " L " << cx + 6 << ' ' << cy - 6
        << "\" stroke=\"black\" stroke-width=\"2\"/>\n"
        << "<text x=\"8\" y=\"" << size + 18
        << "\" font-family=\"sans-serif\" font-size=\"14\">" << name
        << ": phi_J(x_I) at the fluid nodes (red &gt; 0, blue &lt; 0)</text>\n</svg>\n";
  }

  // @sect3{The coupling of one kernel}
  //
  // The kernel is made from the same parameters a scene file sets (`Coupling/Kernel` and
  // `Coupling/Dilation`, the support's half-width in fluid node spacings), for the fluid's
  // velocity element; the CouplingOperator takes it with the fluid's DoFHandler and mapping.
  // reinit() inserts the points as particles (each rank keeps those in its cells) and
  // computes their rows of Phi: for every point I the nodes J in its support and
  // phi_J(x_I). Peskin's function is defined on a uniform Cartesian grid only; the
  // operator refuses it on any other mesh with an InputError that names the cell, which
  // the program prints instead of the figures.
  void
  study(const FluidMesh &fluid, const std::string &kernel_name, const bool write_picture)
  {
    ifem::coupling::CouplingParameters parameters;
    parameters.kernel   = kernel_name;
    parameters.dilation = 2;
    std::unique_ptr<ifem::coupling::CouplingOperator<2>> op;
    try
      {
        op = std::make_unique<ifem::coupling::CouplingOperator<2>>(
          fluid.dof_handler,
          fluid.mapping,
          ifem::coupling::create_kernel<2>(parameters, fluid.fe.base_element(0)));
      }
    catch (const ifem::InputError &e)
      {
        std::cout << std::setw(7) << kernel_name << ": refused: " << e.what() << "\n";
        return;
      }
    const std::vector<Point<2>> points = disk_points();
    op->reinit(points);

    // Reproduction: sum_J phi_J(x_I) = 1 for every point (op.max_row_sum_error()), and a
    // linear velocity field interpolated exactly, v_I = v(x_I). RKPM is built to do both
    // on any mesh (its correction function solves the moment equations, Eq. 19, at every
    // point); the FE kernel does because the Q2 shape functions do; Peskin's function by
    // its moment conditions on a uniform grid.
    const auto error_of = [&](const std::function<Tensor<1, 2>(const Point<2> &)> &f) {
      Vector<double> v;
      op->interpolate(fluid.interpolate(f), v);
      double error = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int c = 0; c < 2; ++c)
          error = std::max(error, std::abs(v[2 * i + c] - f(points[i])[c]));
      return error;
    };
    const double linear = error_of([](const Point<2> &x) {
      return Tensor<1, 2>({0.3 + 0.7 * x[0] - 0.2 * x[1], -1.1 + 0.4 * x[0] + 0.9 * x[1]});
    });
    // A smooth field: the interpolation error is the kernel's smoothing, second order in
    // the node spacing for RKPM and Peskin (their support spans four node spacings per
    // direction), third order for the FE kernel (the Q2 interpolant).
    const double smooth = error_of([](const Point<2> &x) {
      return Tensor<1, 2>({std::sin(2 * x[0]) * std::cos(3 * x[1]),
                           0.5 * std::sin(2 * x[0]) * std::cos(3 * x[1])});
    });

    // Transposes: spread() gives the fluid b = Phi^T F, interpolate() gives the solid
    // Phi v. For any F and v the power the solid sees, F . (Phi v), is the power the fluid
    // receives, (Phi^T F) . v: the identity behind the IFEM step's energy balance. And the
    // spread force sums to the solid's total force, sum_J b_J = sum_I F_I, since each row of
    // Phi sums to one (momentum).
    Vector<double> F(2 * points.size());
    for (unsigned int i = 0; i < F.size(); ++i)
      F[i] = std::cos(0.7 * i) + (i % 2 == 0 ? 0.2 : -0.1);
    TrilinosWrappers::MPI::Vector v(fluid.dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
    for (const auto i : fluid.dof_handler.locally_owned_dofs())
      v[i] = std::sin(1.3 * i);
    v.compress(VectorOperation::insert);
    Vector<double> v_solid;
    op->interpolate(v, v_solid);
    TrilinosWrappers::MPI::Vector b(fluid.dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
    op->spread(F, b);
    const double power_error = std::abs(F * v_solid - b * v) / (F.l2_norm() * v.l2_norm());
    const auto  &nodes       = op->get_nodes();
    Tensor<1, 2> spread_total, solid_total;
    for (unsigned int J = 0; J < nodes.size(); ++J)
      for (unsigned int c = 0; c < 2; ++c)
        if (b.locally_owned_elements().is_element(nodes.dofs[J][c]))
          spread_total[c] += b[nodes.dofs[J][c]];
    for (unsigned int i = 0; i < points.size(); ++i)
      for (unsigned int c = 0; c < 2; ++c)
        solid_total[c] += F[2 * i + c];
    const double momentum_error = (spread_total - solid_total).norm() / solid_total.norm();

    std::cout << std::setw(7) << kernel_name << ": |sum phi - 1| "
              << one_digit(op->max_row_sum_error()) << ", linear field " << one_digit(linear)
              << ", sin cos " << std::scientific << std::setprecision(3) << smooth
              << ", nodes per point " << std::fixed << std::setprecision(1)
              << double(op->n_nonzeros()) / points.size() << ", power "
              << one_digit(power_error) << ", momentum " << one_digit(momentum_error)
              << std::defaultfloat << "\n";

    if (write_picture)
      draw_kernel(fluid, *op, points, kernel_name);
  }
} // namespace Step3



// @sect3{The main function}
//
// Each kernel on the uniform and on the distorted mesh; the pictures are of the distorted
// mesh (and, for Peskin's function, which it refuses, the uniform one).
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      AssertThrow(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1,
                  ExcMessage("step-3 runs on one MPI rank (it prints from every rank)"));
      for (const bool distorted : {false, true})
        {
          const Step3::FluidMesh fluid(distorted);
          std::cout << (distorted ? "distorted" : "uniform") << " 16 x 16 mesh, "
                    << fluid.dof_handler.n_dofs()
                    << " fluid DoFs, 337 solid points, dilation 2:\n";
          for (const std::string kernel : {"rkpm", "peskin", "fe"})
            Step3::study(fluid, kernel, distorted != (kernel == "peskin"));
        }
    }
  catch (std::exception &exc)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "Exception: " << exc.what() << "\n"
                << "----------------------------------------------------" << std::endl;
      return 1;
    }
  return 0;
}
