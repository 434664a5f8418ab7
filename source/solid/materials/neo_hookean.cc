#include <ifem/solid/materials/law_material.templates.h>
#include <ifem/solid/materials/neo_hookean.h>

namespace ifem
{
  namespace solid
  {
    template <typename Number>
    Tensor<2, 3, Number>
    NeoHookean::first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const
    {
      const Tensor<2, 3, Number> C     = transpose(F) * F;
      const Tensor<2, 3, Number> C_inv = invert(C);
      const Tensor<2, 3>         I     = unit_symmetric_tensor<3>();
      const Number               J     = determinant(F);
      const Number               J_23  = std::pow(J, -2. / 3.);
      const Number               a     = 2. * C1 * J_23;
      const Number               b     = a * trace(C) / 3. - 0.5 * kappa * (J * J - 1.);
      const Tensor<2, 3, Number> S     = a * I - b * C_inv;
      return F * S;
    }

    template class LawMaterial<2, NeoHookean>;
    template class LawMaterial<3, NeoHookean>;
  } // namespace solid
} // namespace ifem
