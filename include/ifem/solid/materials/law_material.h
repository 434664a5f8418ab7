#pragma once

#include <ifem/solid/materials/material.h>

namespace ifem
{
  namespace solid
  {
    /**
     * A Material made from a constitutive law written once, in 3D and for any number type:
     *
     *     template <typename Number>
     *     Tensor<2, 3, Number> first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const;
     *
     * plus name(), shear_modulus() and p_wave_modulus(). In 2D the deformation gradient is
     * embedded with F_zz = 1 and the in-plane block of P is returned. The tangent dP/dF is
     * computed by forward-mode automatic differentiation (Sacado, dim x dim derivative
     * directions), so it is exact to round-off for every law without a hand-written
     * linearisation.
     *
     * The definitions are in law_material.templates.h; each law's .cc file instantiates
     * this class for dim = 2 and 3.
     */
    template <int dim, typename Law>
    class LawMaterial : public Material<dim>
    {
    public:
      explicit LawMaterial(const Law &law)
        : law(law)
      {
      }

      Tensor<2, dim>
      first_piola_kirchhoff(const Tensor<2, dim> &F) const override;

      void
      stress_and_tangent(const Tensor<2, dim> &F,
                         Tensor<2, dim>       &P,
                         Tensor<4, dim>       &A) const override;

      Tensor<2, 3>
      cauchy_stress(const Tensor<2, dim> &F) const override;

      std::string
      name() const override
      {
        return law.name();
      }

      double
      shear_modulus() const override
      {
        return law.shear_modulus();
      }

      double
      p_wave_modulus() const override
      {
        return law.p_wave_modulus();
      }

    private:
      Law law;
    };
  } // namespace solid
} // namespace ifem
