#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * St Venant-Kirchhoff law, the material of the Turek-Hron CSM/FSI benchmarks:
     * S = lambda tr(E) I + 2 mu E with the Green-Lagrange strain E = (C - I)/2, P = F S.
     * In 2D this is plane strain (E_zz = 0).
     */
    struct StVenantKirchhoff
    {
      double lambda;
      double mu;

      template <typename Number>
      Tensor<2, 3, Number>
      first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const;

      std::string
      name() const
      {
        return "st venant kirchhoff";
      }
      double
      shear_modulus() const
      {
        return mu;
      }
      double
      p_wave_modulus() const
      {
        return lambda + 2 * mu;
      }
    };
  } // namespace solid
} // namespace ifem
