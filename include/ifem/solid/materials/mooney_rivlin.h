#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * The nearly incompressible Mooney-Rivlin law of the paper, Eq. 14:
     *
     *     W = C1 (J1 - 3) + C2 (J2 - 3) + kappa/2 (J3 - 1)^2,
     *     J1 = I1 I3^(-1/3),  J2 = I2 I3^(-2/3),  J3 = I3^(1/2) = J,
     *
     * with I1, I2, I3 the invariants of C = F^T F; S = 2 dW/dC (Eq. 15) and P = F S.
     * Small-strain limit: shear modulus 2 (C1 + C2), bulk modulus kappa.
     */
    struct MooneyRivlin
    {
      double C1;
      double C2;
      double kappa;

      template <typename Number>
      Tensor<2, 3, Number>
      first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const;

      std::string
      name() const
      {
        return "mooney rivlin";
      }
      double
      shear_modulus() const
      {
        return 2 * (C1 + C2);
      }
      double
      p_wave_modulus() const
      {
        return kappa + 4. / 3. * shear_modulus();
      }
    };
  } // namespace solid
} // namespace ifem
