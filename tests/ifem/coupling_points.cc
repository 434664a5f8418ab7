// Quadrature coupling points (Coupling/Points = quadrature; coupling::PointMap and
// make_quadrature_coupling_points): the Gauss points of a disk's cells (hyper_ball, radius
// 0.15, 80 Q1 cells) linked to its 89 nodes, for a fluid node spacing h = 0.025 at
// densities 1, 2 and 4. Checked against independent expectations, each printed with one
// digit and asserted below 1e-12 by the ABS tolerance:
// - the points' weights sum to the disk mesh's area (GridTools::volume);
// - the map's positions sum_a N_pa x_a are the Gauss points deal.II's mapping places on
//   the cells (FEValues::quadrature_point), here on a sheared configuration;
// - a linear nodal field evaluated at the points is the field there, and projected back
//   (U = M^-1 N^T W v) it is the nodal field again (the L2 projection of a field in the
//   space);
// - the transpose: F . to_nodes(v) = to_points(F) . v for pseudo-random F and v, and the
//   momentum sum_p f_p = sum_a F_a;
// - the consistent inertia (IFEM/Inertia mass = consistent): the nodal force M A
//   (mass_vmult) reaches each point as w_p (N A)_p, the inertia of the point itself, for
//   pseudo-random A; and M 1 is the nodes' lumped masses m_a / rho_s
//   (LagrangianSolid::lumped_mass()), so gravity loads the nodes as with the lumped masses;
// - through a CouplingOperator on a Q2 fluid mesh (8 x 8 cells of [0, 1]^2, the RKPM kernel,
//   1 or 2 ranks): a linear fluid velocity interpolated to the nodes is the field at the
//   nodes (RKPM reproduces it at the points, the projection returns it), and the power
//   identity F . interpolate(v) = spread(F) . v.
// The points per direction per cell (regression values) are ceil(density extent / h), at
// least 2 (Q1: the mass matrix must be integrated exactly).

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/grid_description.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/ifem/coupling_points.h>
#include <ifem/solid/lagrangian_solid.h>

#include <cmath>
#include <iostream>
#include <random>

#include "../test_output.h"

using namespace dealii;
using namespace ifem;
using test::one_digit;

namespace
{
  /** u = (1 + 2x - 3y, -0.5 + x + 4y), a linear field (and 0 pressure). */
  class Linear : public Function<2>
  {
  public:
    Linear(const unsigned int n_components = 2)
      : Function<2>(n_components)
    {
    }
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      if (c == 0)
        return 1 + 2 * p[0] - 3 * p[1];
      if (c == 1)
        return -0.5 + p[0] + 4 * p[1];
      return 0;
    }
  };



  double
  max_difference(const Vector<double> &a, const Vector<double> &b)
  {
    double d = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      d = std::max(d, std::abs(a[i] - b[i]));
    return d;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ConditionalOStream pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);

  GridDescription solid_grid;
  solid_grid.generator           = "hyper_ball";
  solid_grid.arguments           = "0.5, 0.5 : 0.15 : false";
  solid_grid.initial_refinements = 2;
  solid::MaterialParameters material;
  material.model   = "hooke";
  material.density = 3;
  solid::LagrangianSolid<2> solid(solid_grid, material, 1, MPI_COMM_WORLD);
  const unsigned int        n_nodes = solid.n_nodes();
  const Linear              linear;
  const double              h = 0.025;

  // a sheared configuration x = X + (0.3 (Y - 0.5), 0.1 (X - 0.5)): the map's positions
  std::vector<Point<2>> nodes(n_nodes);
  for (unsigned int a = 0; a < n_nodes; ++a)
    {
      const Point<2> X = solid.reference_node(a);
      nodes[a]         = X + Tensor<1, 2>({0.3 * (X[1] - 0.5), 0.1 * (X[0] - 0.5)});
    }

  pcout << "disk: " << solid.get_triangulation().n_active_cells() << " cells, " << n_nodes
        << " nodes, fluid node spacing " << h << "\n";
  for (const double density : {1., 2., 4.})
    {
      const auto  points = make_quadrature_coupling_points(solid, h, density);
      const auto &map    = *points.map;

      // the partition of unity at the points, and the projection of a constant
      std::vector<Point<2>> X(n_nodes);
      for (unsigned int a = 0; a < n_nodes; ++a)
        X[a] = solid.reference_node(a);
      const auto     reference_points = map.positions(X);
      Vector<double> unit(2 * n_nodes), ones(2 * map.n_points()), at_points_of_unit, projected;
      unit = 1;
      ones = 1;
      map.evaluate(unit, at_points_of_unit);
      map.to_nodes(ones, projected);
      pcout << "  density " << density << ": " << map.n_points() << " points, "
            << points.min_per_direction << " ... " << points.max_per_direction
            << " per direction; N 1 = 1 to "
            << one_digit(max_difference(at_points_of_unit, ones))
            << ", projection of 1 is 1 to " << one_digit(max_difference(projected, unit));

      // positions: map against FEValues' quadrature points on the reference and the
      // sheared configuration
      double position_error = 0, weight_sum = 0;
      for (const double w : map.get_weights())
        weight_sum += w;
      {
        unsigned int p = 0;
        for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
          {
            const auto         box    = cell->bounding_box();
            const double       extent = std::max(box.side_length(0), box.side_length(1));
            const unsigned int n =
              std::max(2u, static_cast<unsigned int>(std::ceil(density * extent / h - 1e-9)));
            FEValues<2> values(solid.get_mapping(),
                               solid.get_dof_handler().get_fe(),
                               QGauss<2>(n),
                               update_quadrature_points | update_JxW_values);
            values.reinit(cell);
            for (const unsigned int q : values.quadrature_point_indices())
              {
                const Point<2> X = values.quadrature_point(q);
                position_error   = std::max(position_error, X.distance(reference_points[p]));
                ++p;
              }
          }
        const auto sheared = map.positions(nodes);
        p                  = 0;
        for (const auto &X : reference_points)
          {
            const Point<2> x = X + Tensor<1, 2>({0.3 * (X[1] - 0.5), 0.1 * (X[0] - 0.5)});
            position_error   = std::max(position_error, x.distance(sheared[p++]));
          }
      }
      const double area = GridTools::volume(solid.get_triangulation(), solid.get_mapping());
      pcout << ", positions " << one_digit(position_error) << ", sum of weights - area "
            << one_digit(std::abs(weight_sum - area) / area) << "\n";

      // a linear nodal field at the points, and back
      Vector<double> U(2 * n_nodes), at_points(2 * map.n_points()), back;
      for (unsigned int a = 0; a < n_nodes; ++a)
        for (unsigned int c = 0; c < 2; ++c)
          U[2 * a + c] = linear.value(nodes[a], c);
      Vector<double> evaluated;
      map.evaluate(U, evaluated);
      const auto sheared = map.positions(nodes);
      for (unsigned int p = 0; p < map.n_points(); ++p)
        for (unsigned int c = 0; c < 2; ++c)
          at_points[2 * p + c] = linear.value(sheared[p], c);
      map.to_nodes(at_points, back);
      pcout << "    linear field: at the points "
            << one_digit(max_difference(evaluated, at_points))
            << ", projected back to the nodes " << one_digit(max_difference(back, U)) << "\n";

      // the transpose and the momentum
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> uniform(-1, 1);
      Vector<double>                         F(2 * n_nodes), v(2 * map.n_points());
      for (auto &x : F)
        x = uniform(random);
      for (auto &x : v)
        x = uniform(random);
      Vector<double> f, V;
      map.to_points(F, f);
      map.to_nodes(v, V);
      double sum_F[2] = {0, 0}, sum_f[2] = {0, 0};
      for (unsigned int i = 0; i < F.size(); ++i)
        sum_F[i % 2] += F[i];
      for (unsigned int i = 0; i < f.size(); ++i)
        sum_f[i % 2] += f[i];
      pcout << "    F . to_nodes(v) - to_points(F) . v: "
            << one_digit(std::abs(F * V - f * v) / std::abs(F * V)) << ", momentum "
            << one_digit(std::max(std::abs(sum_F[0] - sum_f[0]), std::abs(sum_F[1] - sum_f[1])))
            << "\n";

      // the consistent inertia: to_points(M A) = W N A, and M 1 = m / rho_s
      Vector<double> A(2 * n_nodes), MA, inertia, N_A;
      for (auto &x : A)
        x = uniform(random);
      map.mass_vmult(A, MA);
      map.to_points(MA, inertia);
      map.evaluate(A, N_A);
      double inertia_error = 0, inertia_scale = 0;
      for (unsigned int p = 0; p < map.n_points(); ++p)
        for (unsigned int c = 0; c < 2; ++c)
          {
            const double expected = map.get_weights()[p] * N_A[2 * p + c];
            inertia_error = std::max(inertia_error, std::abs(inertia[2 * p + c] - expected));
            inertia_scale = std::max(inertia_scale, std::abs(expected));
          }
      Vector<double> M_unit;
      map.mass_vmult(unit, M_unit);
      const Vector<double> lumped    = solid.lumped_mass();
      double               mass_diff = 0, mass_scale = 0;
      for (unsigned int a = 0; a < n_nodes; ++a)
        for (unsigned int c = 0; c < 2; ++c)
          {
            const double m = lumped[solid.node_dofs(a)[c]] / material.density;
            mass_diff      = std::max(mass_diff, std::abs(M_unit[2 * a + c] - m));
            mass_scale     = std::max(mass_scale, m);
          }
      pcout << "    to_points(M A) - w N A: " << one_digit(inertia_error / inertia_scale)
            << ", M 1 - m / rho_s: " << one_digit(mass_diff / mass_scale) << "\n";
    }

  // through the coupling, on a fluid mesh
  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  GridGenerator::hyper_cube(tria, 0, 1);
  tria.refine_global(3);
  FESystem<2>   fe(FE_Q<2>(2), 2, FE_Q<2>(1), 1);
  DoFHandler<2> dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  MappingQ<2>                   mapping(1);
  TrilinosWrappers::MPI::Vector velocity(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
  VectorTools::interpolate(mapping, dof_handler, Linear(3), velocity);

  coupling::CouplingParameters  parameters;
  coupling::CouplingOperator<2> coupling(
    dof_handler, mapping, coupling::create_kernel<2>(parameters, fe.base_element(0)));
  const double fluid_spacing = 1. / 16;
  const auto   points        = make_quadrature_coupling_points(solid, fluid_spacing, 2);
  coupling.set_point_map(points.map);
  coupling.reinit(nodes);
  Vector<double> interpolated, U(2 * n_nodes);
  coupling.interpolate(velocity, interpolated);
  for (unsigned int a = 0; a < n_nodes; ++a)
    for (unsigned int c = 0; c < 2; ++c)
      U[2 * a + c] = linear.value(nodes[a], c);
  std::mt19937                           random(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Vector<double>                         F(2 * n_nodes);
  for (auto &x : F)
    x = uniform(random);
  TrilinosWrappers::MPI::Vector spread(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
  spread = 0;
  coupling.spread(F, spread);
  const double solid_power = F * interpolated;
  const double fluid_power = spread * velocity;
  pcout << "coupling on 8 x 8 Q2 cells (" << coupling.n_coupling_points()
        << " coupling points for " << coupling.n_points()
        << " solid points): linear velocity at the nodes "
        << one_digit(max_difference(interpolated, U)) << ", power identity "
        << one_digit(std::abs(solid_power - fluid_power) / std::abs(solid_power)) << "\n";
}
