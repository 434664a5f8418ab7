// Every solid material: P(I) = 0, the tangent against a central difference of P, frame
// indifference P(QF) = Q P(F), a symmetric Cauchy stress, the small-strain limit against
// linear elasticity with the model's own moduli, and the clear error at nu = 0.5.
//
// The error figures are printed with 1 digit and compared with an absolute tolerance (see
// tests/solid/CMakeLists.txt), so the test fails when one of them exceeds it; the stresses at a
// fixed F are printed to 7 digits as a regression.

#include <deal.II/base/symmetric_tensor.h>

#include <ifem/base/input_error.h>
#include <ifem/solid/materials/material_parameters.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  /** A fixed, non-symmetric deformation gradient with det > 0. */
  template <int dim>
  Tensor<2, dim>
  some_deformation(const double amplitude)
  {
    Tensor<2, dim> F;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        F[i][j] = (i == j ? 1. : 0.) + amplitude * std::sin(1.3 * i + 2.1 * j + 0.7);
    return F;
  }

  template <int dim>
  Tensor<2, dim>
  rotation()
  {
    Tensor<2, dim> Q;
    const double   angle = 0.7;
    if (dim == 2)
      {
        Q[0][0] = std::cos(angle);
        Q[0][1] = -std::sin(angle);
        Q[1][0] = std::sin(angle);
        Q[1][1] = std::cos(angle);
      }
    else
      {
        // Rodrigues: axis (1, 2, 3) / |.|
        Tensor<1, dim> n;
        for (unsigned int i = 0; i < dim; ++i)
          n[i] = (i + 1.) / std::sqrt(14.);
        Tensor<2, dim> K;
        K[0][1] = -n[2];
        K[0][2] = n[1];
        K[1][0] = n[2];
        K[1][2] = -n[0];
        K[2][0] = -n[1];
        K[2][1] = n[0];
        Q       = unit_symmetric_tensor<dim>();
        Q += std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
      }
    return Q;
  }

  using test::one_digit;

  template <int dim>
  void
  check(const solid::MaterialParameters &parameters, const std::string &label)
  {
    const auto   material = solid::create_material<dim>(parameters);
    const double mu       = material->shear_modulus();
    const double lambda   = material->p_wave_modulus() - 2 * mu;
    std::cout << dim << "d " << label << " (" << material->name() << "): mu = " << mu
              << ", lambda = " << lambda << std::endl;

    const Tensor<2, dim> I = unit_symmetric_tensor<dim>();
    std::cout << "  |P(I)| / mu                          = "
              << one_digit(material->first_piola_kirchhoff(I).norm() / mu) << std::endl;

    // tangent against a central difference of P at a large deformation
    const Tensor<2, dim> F = some_deformation<dim>(0.3);
    Tensor<2, dim>       P;
    Tensor<4, dim>       A;
    material->stress_and_tangent(F, P, A);
    double       tangent_error = 0, A_max = 0;
    const double h = 1e-6;
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int l = 0; l < dim; ++l)
        {
          Tensor<2, dim> Fp = F, Fm = F;
          Fp[k][l] += h;
          Fm[k][l] -= h;
          const Tensor<2, dim> dP =
            (material->first_piola_kirchhoff(Fp) - material->first_piola_kirchhoff(Fm)) /
            (2 * h);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              {
                tangent_error = std::max(tangent_error, std::abs(dP[i][j] - A[i][j][k][l]));
                A_max         = std::max(A_max, std::abs(A[i][j][k][l]));
              }
        }
    std::cout << "  max |dP/dF - central diff.| / max|A| = " << one_digit(tangent_error / A_max)
              << std::endl;

    const Tensor<2, dim> Q = rotation<dim>();
    std::cout << "  |P(QF) - Q P(F)| / |P|               = "
              << one_digit((material->first_piola_kirchhoff(Q * F) - Q * P).norm() / P.norm())
              << std::endl;

    const Tensor<2, 3> sigma = material->cauchy_stress(F);
    std::cout << "  |sigma - sigma^T| / |sigma|          = "
              << one_digit((sigma - transpose(sigma)).norm() / sigma.norm()) << std::endl;

    // small strain: P(I + eps H) / eps -> lambda tr(sym H) I + 2 mu sym H
    const double         eps    = 1e-6;
    const Tensor<2, dim> H      = some_deformation<dim>(1.) - I;
    const Tensor<2, dim> e      = 0.5 * (H + transpose(H));
    const Tensor<2, dim> linear = lambda * trace(e) * I + 2 * mu * e;
    const Tensor<2, dim> Pe     = material->first_piola_kirchhoff(I + eps * H) / eps;
    std::cout << "  small strain: |P - P_lin| / (|P_lin| eps) = " << std::setprecision(2)
              << (Pe - linear).norm() / linear.norm() / eps << " (eps = 1e-6)" << std::endl;

    std::cout << "  P(F) / mu:";
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        std::cout << ' ' << std::setprecision(7) << P[i][j] / mu;
    std::cout << std::endl;
  }

  template <int dim>
  void
  expect_error(const solid::MaterialParameters &parameters)
  {
    try
      {
        solid::create_material<dim>(parameters);
        std::cout << dim << "d " << parameters.model << ": no error (wrong)" << std::endl;
      }
    catch (const InputError &e)
      {
        std::cout << dim << "d error: " << e.what() << std::endl;
      }
  }
} // namespace



int
main()
{
  solid::MaterialParameters p;
  p.young_modulus = 1.4e6;
  p.poisson_ratio = 0.4;
  for (const std::string model :
       {"mooney rivlin", "neo hookean", "st venant kirchhoff", "hooke"})
    {
      p.model = model;
      check<2>(p, "E, nu");
      check<3>(p, "E, nu");
    }
  p.model        = "hooke";
  p.plane_stress = true;
  check<2>(p, "plane stress, E, nu");
  p.poisson_ratio = 0.5;
  check<2>(p, "plane stress, nu = 0.5 (the paper's leaflet)");

  // the model's own constants
  solid::MaterialParameters own;
  own.young_poisson = false;
  own.model         = "mooney rivlin";
  own.C1            = 0.8e5;
  own.C2            = 0.2e5;
  own.bulk_modulus  = 1e7;
  check<2>(own, "C1, C2, kappa");
  check<3>(own, "C1, C2, kappa");

  // nu = 0.5 where the model cannot take it
  p.plane_stress = false;
  for (const std::string model : {"mooney rivlin", "st venant kirchhoff", "hooke"})
    {
      p.model = model;
      expect_error<2>(p);
    }
  p.model = "hooke";
  expect_error<3>(p);
  p.model         = "neo hookean";
  p.plane_stress  = true;
  p.poisson_ratio = 0.3;
  expect_error<2>(p);
}
