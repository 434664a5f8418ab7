#include <ifem/solid/materials/law_material.templates.h>
#include <ifem/solid/materials/mooney_rivlin.h>

namespace ifem
{
  namespace solid
  {
    template <typename Number>
    Tensor<2, 3, Number>
    MooneyRivlin::first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const
    {
      const Tensor<2, 3, Number> C     = transpose(F) * F;
      const Tensor<2, 3, Number> C_inv = invert(C);
      const Tensor<2, 3>         I     = unit_symmetric_tensor<3>();
      const Number               I1    = trace(C);
      const Number               I2    = 0.5 * (I1 * I1 - double_contract<0, 0, 1, 1>(C, C));
      const Number               J     = determinant(F);
      const Number               I3    = J * J;
      const Number               I3_13 = std::pow(I3, -1. / 3.);
      const Number               I3_23 = I3_13 * I3_13;
      // S = 2 dW/dC with dI1/dC = I, dI2/dC = I1 I - C, dI3/dC = I3 C^-1
      // (Sacado's expression templates: every scalar factor is made a Number first)
      const Number               a1 = 2. * C1 * I3_13;
      const Number               a2 = 2. * C2 * I3_23;
      const Number               b1 = a1 * I1 / 3. + a2 * 2. * I2 / 3. - kappa * (J - 1.) * J;
      const Number               b0 = a1 + a2 * I1;
      const Tensor<2, 3, Number> S  = b0 * I - a2 * C - b1 * C_inv;
      return F * S;
    }

    template class LawMaterial<2, MooneyRivlin>;
    template class LawMaterial<3, MooneyRivlin>;
  } // namespace solid
} // namespace ifem
