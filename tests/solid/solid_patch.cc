// The solid's nodal quantities on a distorted mesh, in 2D and 3D, Q1 and Q2:
// - patch test: a linear displacement field gives a uniform P (max deviation printed) and a
//   zero internal force at every interior node (relative to the boundary forces);
// - the lumped masses sum to rho_s |Omega_0|;
// - a rigid rotation of the solid and a rigid velocity field give no internal force and no
//   artificial-fluid viscous force;
// - Eq. 23a: with zero stress the interaction force is -(1 - rho/rho_s) m_I (a_I - g);
// - the assembled tangent stiffness K = d f_int / du (LagrangianSolid::tangent_stiffness,
//   what the semi-implicit coupling and the sign-flip eigenvalue use) against central
//   differences of the internal force, at a large rotation with strain, for every material.
//   Printed: whether the relative error max |K d - FD| / max |K d| is below 1e-6. The
//   difference quotient with step 1e-6 (relative to the displacement) has truncation and
//   round-off errors of about 1e-9 here; a missing term (e.g. the geometric stiffness at a
//   0.9 rad rotation) gives an error of order 1.

#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_values.h>

#include <ifem/base/input_error.h>
#include <ifem/solid/lagrangian_solid.h>

#include <iomanip>
#include <iostream>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  using test::one_digit;

  /** The box of every check, mapped by a curved, non-affine map: every cell is a general
   * quadrilateral/hexahedron. */
  template <int dim>
  GridDescription
  distorted_box()
  {
    GridDescription grid;
    grid.section   = "Solid grid";
    grid.generator = "subdivided_hyper_rectangle";
    grid.arguments =
      dim == 2 ? "4, 3 : 0, 0 : 1, 0.75 : false" : "3, 2, 2 : 0, 0, 0 : 1, 0.5, 0.5 : false";
    grid.initial_refinements   = 0;
    grid.vertex_transformation = dim == 2 ?
                                   "x + 0.08*sin(5*y) + 0.05*x*y; y + 0.06*sin(4*x)" :
                                   "x + 0.08*sin(5*y); y + 0.06*sin(4*z); z + 0.05*x*y";
    return grid;
  }

  /** The material of every check: E = 1e4, nu = 0.3, rho_s = 3. */
  solid::MaterialParameters
  test_material(const std::string &model)
  {
    solid::MaterialParameters material;
    material.model         = model;
    material.young_modulus = 1e4;
    material.poisson_ratio = 0.3;
    material.density       = 3;
    return material;
  }

  template <int dim>
  void
  check(const unsigned int degree, const std::string &model)
  {
    const GridDescription           grid     = distorted_box<dim>();
    const solid::MaterialParameters material = test_material(model);
    solid::LagrangianSolid<dim>     solid(grid, material, degree, MPI_COMM_WORLD);
    std::cout << dim << "d Q" << degree << " " << model << ": " << solid.n_nodes() << " nodes"
              << std::endl;

    // which nodes are on the boundary
    const IndexSet    boundary_dofs = DoFTools::extract_boundary_dofs(solid.get_dof_handler());
    std::vector<bool> on_boundary(solid.n_nodes(), false);
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      on_boundary[n] = boundary_dofs.is_element(solid.node_dofs(n)[0]);

    // linear displacement u = G X + b
    Tensor<2, dim> G;
    Tensor<1, dim> b;
    for (unsigned int i = 0; i < dim; ++i)
      {
        b[i] = 0.1 * (i + 1);
        for (unsigned int j = 0; j < dim; ++j)
          G[i][j] = 0.05 * std::sin(1.7 * i + 0.9 * j + 0.3);
      }
    Vector<double> u(solid.n_dofs());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        u[solid.node_dofs(n)[c]] = (G * solid.reference_node(n))[c] + b[c];

    // uniform stress
    const Tensor<2, dim>        F_exact = unit_symmetric_tensor<dim>() + G;
    const Tensor<2, dim>        P_exact = solid.get_material().first_piola_kirchhoff(F_exact);
    QGauss<dim>                 quadrature(degree + 1);
    FEValues<dim>               fe_values(solid.get_mapping(),
                            solid.get_dof_handler().get_fe(),
                            quadrature,
                            update_gradients);
    std::vector<Tensor<2, dim>> grad_u(quadrature.size());
    double                      P_deviation = 0;
    for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
      {
        fe_values.reinit(cell);
        fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad_u);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          P_deviation = std::max(P_deviation,
                                 (solid.get_material().first_piola_kirchhoff(
                                    unit_symmetric_tensor<dim>() + grad_u[q]) -
                                  P_exact)
                                     .norm() /
                                   P_exact.norm());
      }
    std::cout << "  patch test: max |P - P_exact| / |P_exact|          = "
              << one_digit(P_deviation) << std::endl;

    Vector<double> f;
    solid.internal_force(u, f);
    double interior = 0, boundary = 0;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        (on_boundary[n] ? boundary : interior) =
          std::max(on_boundary[n] ? boundary : interior, std::abs(f[solid.node_dofs(n)[c]]));
    std::cout << "  patch test: max interior |f_int| / max boundary   = "
              << one_digit(interior / boundary) << std::endl;

    // lumped mass
    const Vector<double> m      = solid.lumped_mass();
    double               m_sum  = 0;
    double               m_min  = 1e300;
    double               volume = 0;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        m_sum += m[solid.node_dofs(n)[0]];
        m_min = std::min(m_min, m[solid.node_dofs(n)[0]]);
      }
    for (const auto &cell : solid.get_triangulation().active_cell_iterators())
      volume += cell->measure();
    std::cout << "  sum m_I = " << std::setprecision(8) << m_sum
              << ", rho_s |Omega_0| (straight cells) = " << 3 * volume
              << ", all m_I > 0: " << (m_min > 0 ? "yes" : "no") << std::endl;

    // a rigid rotation (u = (R - I) X) gives no internal force
    Tensor<2, dim> R     = unit_symmetric_tensor<dim>();
    const double   angle = 0.9;
    R[0][0]              = std::cos(angle);
    R[0][1]              = -std::sin(angle);
    R[1][0]              = std::sin(angle);
    R[1][1]              = std::cos(angle);
    Vector<double> u_rot(solid.n_dofs()), v_rigid(solid.n_dofs());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        const Point<dim> X = solid.reference_node(n);
        const auto       x = R * X;
        for (unsigned int c = 0; c < dim; ++c)
          u_rot[solid.node_dofs(n)[c]] = x[c] - X[c];
        // rigid velocity about the rotated body: w x x with w along z, plus a translation
        v_rigid[solid.node_dofs(n)[0]] = -0.7 * x[1] + 0.2;
        v_rigid[solid.node_dofs(n)[1]] = 0.7 * x[0] - 0.1;
      }
    solid.internal_force(u_rot, f);
    std::cout << "  rigid rotation: max |f_int| / (mu |Omega_0|^(1-1/d)) = "
              << one_digit(f.linfty_norm() / (solid.get_material().shear_modulus() *
                                              std::pow(volume, 1. - 1. / dim)))
              << std::endl;
    solid.artificial_fluid_viscous_force(u_rot, v_rigid, 1., f);
    std::cout << "  rigid velocity: max |viscous force|           = "
              << one_digit(f.linfty_norm()) << std::endl;

    // Eq. 23a with no stress: -(1 - rho/rho_s) m (a - g)
    Vector<double> a(solid.n_dofs()), zero(solid.n_dofs()), F;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      a[solid.node_dofs(n)[0]] = 2.;
    std::vector<double> g(dim, 0.);
    g[1] = -10;
    solid.interaction_force(zero, zero, a, m, g, 1., 0., F);
    double sum_x = 0, sum_y = 0;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        sum_x += F[solid.node_dofs(n)[0]];
        sum_y += F[solid.node_dofs(n)[1]];
      }
    std::cout << "  Eq. 23a, no stress: sum F_x = " << sum_x << " (expected "
              << -(1 - 1. / 3) * m_sum * 2 << "), sum F_y = " << sum_y << " (expected "
              << (1 - 1. / 3) * m_sum * (-10) << ")" << std::endl;
  }



  template <int dim>
  void
  check_tangent(const unsigned int degree, const std::string &model)
  {
    const GridDescription           grid     = distorted_box<dim>();
    const solid::MaterialParameters material = test_material(model);
    solid::LagrangianSolid<dim>     solid(grid, material, degree, MPI_COMM_WORLD);

    // u: a rotation by 0.9 rad about z with a 5 % stretch and a shear that varies in space
    Vector<double> u(solid.n_dofs()), d(solid.n_dofs());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        const Point<dim> X = solid.reference_node(n);
        Point<dim>       y = X;
        y[0] *= 1.05;
        y[0] += 0.03 * std::sin(3 * X[1]);
        const double angle = 0.9;
        Point<dim>   x     = y;
        x[0]               = std::cos(angle) * y[0] - std::sin(angle) * y[1];
        x[1]               = std::sin(angle) * y[0] + std::cos(angle) * y[1];
        for (unsigned int c = 0; c < dim; ++c)
          {
            u[solid.node_dofs(n)[c]] = x[c] - X[c];
            d[solid.node_dofs(n)[c]] = std::sin(1.3 * n + 0.7 * c + 0.1);
          }
      }
    SparseMatrix<double> K;
    Vector<double>       f0, Kd(solid.n_dofs()), f_plus, f_minus;
    solid.tangent_stiffness(u, K, f0);
    K.vmult(Kd, d);
    const double   h = 1e-6 * u.linfty_norm();
    Vector<double> u_plus(u), u_minus(u);
    u_plus.add(h, d);
    u_minus.add(-h, d);
    solid.internal_force(u_plus, f_plus);
    solid.internal_force(u_minus, f_minus);
    Vector<double> error(f_plus);
    error -= f_minus;
    error /= 2 * h;
    error -= Kd;
    const double relative = error.linfty_norm() / Kd.linfty_norm();
    std::cout << dim << "d Q" << degree << " " << model
              << ": tangent stiffness against central differences, relative error below 1e-6: "
              << (relative < 1e-6 ? "yes" : "no") << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string model : {"st venant kirchhoff", "mooney rivlin"})
    for (const unsigned int degree : {1u, 2u})
      {
        check<2>(degree, model);
        check<3>(degree, model);
      }
  for (const std::string model :
       {"st venant kirchhoff", "mooney rivlin", "neo hookean", "hooke"})
    for (const unsigned int degree : {1u, 2u})
      {
        check_tangent<2>(degree, model);
        check_tangent<3>(degree, model);
      }
}
