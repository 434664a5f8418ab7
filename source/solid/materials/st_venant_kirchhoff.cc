#include <ifem/solid/materials/law_material.templates.h>
#include <ifem/solid/materials/st_venant_kirchhoff.h>

namespace ifem
{
  namespace solid
  {
    template <typename Number>
    Tensor<2, 3, Number>
    StVenantKirchhoff::first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const
    {
      const Tensor<2, 3>         I = unit_symmetric_tensor<3>();
      const Tensor<2, 3, Number> E = 0.5 * (transpose(F) * F - I);
      const Number               a = lambda * trace(E);
      const Tensor<2, 3, Number> S = a * I + (2. * mu) * E;
      return F * S;
    }

    template class LawMaterial<2, StVenantKirchhoff>;
    template class LawMaterial<3, StVenantKirchhoff>;
  } // namespace solid
} // namespace ifem
