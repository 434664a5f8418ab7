#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * A solid's constitutive law in the reference configuration: the first Piola-Kirchhoff
     * stress P(F) (so that the internal force is the integral of P : grad_X N), its tangent
     * dP/dF, and the Cauchy stress for output.
     *
     * Convention: P = J sigma F^{-T}, the transpose of the nominal stress J F^{-1} sigma the
     * paper writes below its Eq. 16. In 2D the deformation is embedded in 3D with F_zz = 1
     * (plane strain), except for the Hooke model in plane stress, where sigma_zz = 0.
     *
     * Every implementation must satisfy P(I) = 0 and be frame indifferent, P(QF) = Q P(F);
     * tests/solid/materials.cc checks both, the tangent and the small-strain limit.
     */
    template <int dim>
    class Material
    {
    public:
      virtual ~Material() = default;

      /** First Piola-Kirchhoff stress at the deformation gradient @p F (det F > 0). */
      virtual Tensor<2, dim>
      first_piola_kirchhoff(const Tensor<2, dim> &F) const = 0;

      /** P(F) and its tangent A[i][J][k][L] = dP_iJ / dF_kL. */
      virtual void
      stress_and_tangent(const Tensor<2, dim> &F,
                         Tensor<2, dim>       &P,
                         Tensor<4, dim>       &A) const = 0;

      /** The Cauchy stress, as a 3x3 tensor (in 2D: sigma_zz of plane strain included). */
      virtual Tensor<2, 3>
      cauchy_stress(const Tensor<2, dim> &F) const = 0;

      /** The model's name, as in the parameter file. */
      virtual std::string
      name() const = 0;

      /** Shear modulus mu of the small-strain limit. */
      virtual double
      shear_modulus() const = 0;

      /**
       * Modulus of longitudinal (P) waves in the small-strain limit, lambda + 2 mu (plane
       * stress: E / (1 - nu^2)); sqrt(p_wave_modulus / rho_s) is the fastest wave speed.
       */
      virtual double
      p_wave_modulus() const = 0;
    };
  } // namespace solid
} // namespace ifem
