#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * Compressible neo-Hookean law with an isochoric/volumetric split (the form of deal.II's
     * step-44, which OpenIFEM uses):
     *
     *     W = C1 (J^(-2/3) I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J),
     *
     * S = 2 C1 J^(-2/3) (I - I1/3 C^-1) + kappa/2 (J^2 - 1) C^-1, P = F S.
     * Small-strain limit: shear modulus 2 C1, bulk modulus kappa.
     */
    struct NeoHookean
    {
      double C1;
      double kappa;

      template <typename Number>
      Tensor<2, 3, Number>
      first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const;

      std::string
      name() const
      {
        return "neo hookean";
      }
      double
      shear_modulus() const
      {
        return 2 * C1;
      }
      double
      p_wave_modulus() const
      {
        return kappa + 4. / 3. * shear_modulus();
      }
    };
  } // namespace solid
} // namespace ifem
