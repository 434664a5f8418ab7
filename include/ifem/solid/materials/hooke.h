#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * The paper's linear elastic Hooke law, Eq. 16: the stress is linear in the
     * Green-Lagrange strain E, sigma_hat = lambda tr(E) I + 2 mu E (in plane stress
     * lambda = E nu / (1 - nu^2) and sigma_zz = 0, which is Eq. 16a-c), and P = J sigma F^{-T}
     * as the paper states below Eq. 16.
     *
     * Read literally, sigma = sigma_hat(E) is not frame indifferent: E does not change under a
     * rigid rotation F -> QF, so sigma would not rotate with the body and a bending leaflet
     * would carry spurious stresses. sigma_hat is therefore taken as the stress in the
     * material's own (unrotated) frame and rotated into the current one with the rotation of
     * the polar decomposition F = R U: sigma = R sigma_hat R^T. For small rotations this is
     * Eq. 16 exactly; for every deformation P(QF) = Q P(F).
     */
    struct Hooke
    {
      double lambda; ///< plane stress: E nu / (1 - nu^2)
      double mu;
      bool   plane_stress;

      template <typename Number>
      Tensor<2, 3, Number>
      first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const;

      std::string
      name() const
      {
        return "hooke";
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
